# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 90.80075635040089 90.69798785785297 90.90352484294881
3 91.23052820737615 91.13398702380702 91.32706939094528
5 83.01994662347364 80.79200129288405 85.24789195406323
7 78.52720406553851 78.45793908310718 78.59646904796985
9 84.6788190348537 83.79326442704254 85.56437364266486
11 90.57539682539682 90.43125334181413 90.71954030897952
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
1 87.47246068525412 86.38067677134453 88.56424459916371
3 85.77039814318873 84.74490494471237 86.79589134166508
5 76.67801096615618 75.58728911504122 77.76873281727114
7 75.20836783131865 74.51090353873532 75.90583212390199
9 83.67074701820464 82.934722322651 84.40677171375827
11 89.82204861111113 89.49436482485805 90.1497323973642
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
set output "/work/runs_t1/ablation_toy_short_self_attention_ground/plots/terrain_accuracy_by_boundary_distance.svg"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention", \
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
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_self_attention_ground/plots/terrain_accuracy_by_boundary_distance.png"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention", \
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
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
unset output
