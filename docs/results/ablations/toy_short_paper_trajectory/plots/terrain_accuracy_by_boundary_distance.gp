# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 86.3647799728081 80.19257449715442 92.53698544846176
3 70.98964804676983 38.93624987292221 103.04304622061744
5 64.13378279421168 49.33692756087096 78.9306380275524
7 70.88492924323322 65.67887148015717 76.09098700630926
9 83.52526605412588 82.83703760660086 84.2134945016509
11 90.28880070546738 89.8687707477236 90.70883066321116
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
1 85.12243916027248 79.31486985844589 90.93000846209907
3 67.96331012319229 38.268479936287484 97.65814031009708
5 62.951408583853286 50.14696566377228 75.7558515039343
7 70.32897278798917 67.11641014580746 73.54153543017088
9 83.16854990583805 82.58678538812349 83.75031442355261
11 90.51649305555554 90.08300815200872 90.94997795910237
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
set output "/work/runs_t1/ablation_toy_short_paper_trajectory/plots/terrain_accuracy_by_boundary_distance.svg"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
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
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_paper_trajectory/plots/terrain_accuracy_by_boundary_distance.png"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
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
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
unset output
