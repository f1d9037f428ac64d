# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 86.23812383919454 84.68449018419031 87.79175749419878
3 79.81130506157216 78.05363520583099 81.56897491731333
5 66.40613211798349 65.23954985823626 67.57271437773072
7 69.85119924572138 68.09016891489478 71.61222957654797
9 82.74004095313508 82.32738012856699 83.15270177770317
11 89.4731040564374 88.7065547332137 90.23965337966112
EOD
$d0_1 << EOD
1 48.54015337002073 48.54015337002073 48.54015337002073
3 50.604534099934135 50.604534099934135 50.604534099934135
5 49.55102965702673 49.55102965702673 49.55102965702673
7 45.0858974658049 45.0858974658049 45.0858974658049
9 47.32571100217367 47.32571100217367 47.32571100217367
11 65.16754850088184 65.16754850088184 65.16754850088184
EOD
$d0_2 << EOD
1 11.03481996627145 11.03481996627145 11.03481996627145
3 30.045701798833647 30.045701798833647 30.045701798833647
5 48.75914625094348 48.75914625094348 48.75914625094348
7 66.05103747450549 66.05103747450549 66.05103747450549
9 82.40770268071972 82.40770268071972 82.40770268071972
11 89.61640211640211 89.61640211640211 89.61640211640211
EOD
$d0_3 << EOD
1 48.54015337002073 48.54015337002073 48.54015337002073
3 50.604534099934135 50.604534099934135 50.604534099934135
5 49.55102965702673 49.55102965702673 49.55102965702673
7 45.0858974658049 45.0858974658049 45.0858974658049
9 47.32571100217367 47.32571100217367 47.32571100217367
11 65.16754850088184 65.16754850088184 65.16754850088184
EOD
$d1_0 << EOD
1 81.65565094076833 81.0261337994505 82.28516808208614
3 75.42403142296018 74.90350845373227 75.9445543921881
5 63.31773492153527 60.90684885303168 65.72862099003886
7 71.08240878732681 69.6559191384592 72.50889843619443
9 81.0420590081607 80.75318800793785 81.33093000838356
11 87.4782986111111 86.09825407156382 88.85834315065838
EOD
$d1_1 << EOD
1 48.332447010559896 48.332447010559896 48.332447010559896
3 49.276914836636315 49.276914836636315 49.276914836636315
5 49.09245604083949 49.09245604083949 49.09245604083949
7 50.10763371419109 50.10763371419109 50.10763371419109
9 51.082862523540484 51.082862523540484 51.082862523540484
11 63.411458333333336 63.411458333333336 63.411458333333336
EOD
$d1_2 << EOD
1 10.597888019448455 10.597888019448455 10.597888019448455
3 30.38296732726299 30.38296732726299 30.38296732726299
5 49.766023823028924 49.766023823028924 49.766023823028924
7 67.8589170392449 67.8589170392449 67.8589170392449
9 83.09792843691149 83.09792843691149 83.09792843691149
11 90.88541666666667 90.88541666666667 90.88541666666667
EOD
$d1_3 << EOD
1 48.332447010559896 48.332447010559896 48.332447010559896
3 49.276914836636315 49.276914836636315 49.276914836636315
5 49.09245604083949 49.09245604083949 49.09245604083949
7 49.95860241761881 49.95860241761881 49.95860241761881
9 50.9180790960452 50.9180790960452 50.9180790960452
11 63.411458333333336 63.411458333333336 63.411458333333336
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_no_attention_ground/plots/terrain_accuracy_by_boundary_distance.svg"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
set title "terrain accuracy by distance to the next boundary (test)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_no_attention_ground/plots/terrain_accuracy_by_boundary_distance.png"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
set title "terrain accuracy by distance to the next boundary (test)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
unset output
