# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 92.36992495662851 91.92630656349286 92.81354334976416
3 92.2172340809758 90.77074679385342 93.66372136809818
5 85.2873340468886 83.06059846039658 87.51406963338063
7 80.33337179270909 78.96503877537455 81.70170481004362
9 85.22053067356964 84.39951438282559 86.0415469643137
11 89.27718040621266 88.60463977005988 89.94972104236545
EOD
$d0_1 << EOD
1 52.197609402525565 52.197609402525565 52.197609402525565
3 51.569303041700444 51.569303041700444 51.569303041700444
5 49.369864576728446 49.369864576728446 49.369864576728446
7 48.10291750466974 48.10291750466974 48.10291750466974
9 48.204931940095115 48.204931940095115 48.204931940095115
11 56.45537258440484 56.45537258440484 56.45537258440484
EOD
$d0_2 << EOD
1 11.364547382214454 11.364547382214454 11.364547382214454
3 30.39722725313433 30.39722725313433 30.39722725313433
5 49.81607179536144 49.81607179536144 49.81607179536144
7 67.67156952184968 67.67156952184968 67.67156952184968
9 82.13657848438875 82.13657848438875 82.13657848438875
11 89.8146059436382 89.8146059436382 89.8146059436382
EOD
$d0_3 << EOD
1 52.197609402525565 52.197609402525565 52.197609402525565
3 51.569303041700444 51.569303041700444 51.569303041700444
5 49.369864576728446 49.369864576728446 49.369864576728446
7 48.10291750466974 48.10291750466974 48.10291750466974
9 48.204931940095115 48.204931940095115 48.204931940095115
11 56.45537258440484 56.45537258440484 56.45537258440484
EOD
$d1_0 << EOD
1 86.73772699828153 86.07021929288821 87.40523470367485
3 86.07098503170141 85.38472791843571 86.75724214496711
5 76.3299615997003 72.06350117257897 80.59642202682163
7 74.11592383343796 71.6723659083612 76.55948175851472
9 82.67821921668074 82.38135661445892 82.97508181890257
11 88.34042553191489 87.35893084300673 89.32192022082305
13 91.66666666666667 91.66666666666666 91.66666666666669
EOD
$d1_1 << EOD
1 49.94426640657657 49.94426640657657 49.94426640657657
3 49.74834956533107 49.74834956533107 49.74834956533107
5 48.18066872717056 48.18066872717056 48.18066872717056
7 49.18392969240427 49.18392969240427 49.18392969240427
9 53.13820794590024 53.13820794590024 53.13820794590024
11 63.57446808510638 63.57446808510638 63.57446808510638
13 91.66666666666667 91.66666666666667 91.66666666666667
EOD
$d1_2 << EOD
1 10.784450327434861 10.784450327434861 10.784450327434861
3 30.400679782992352 30.400679782992352 30.400679782992352
5 48.64428210171396 48.64428210171396 48.64428210171396
7 66.38418079096046 66.38418079096046 66.38418079096046
9 81.56170752324599 81.56170752324599 81.56170752324599
11 89.6595744680851 89.6595744680851 89.6595744680851
13 91.66666666666667 91.66666666666667 91.66666666666667
EOD
$d1_3 << EOD
1 49.94426640657657 49.94426640657657 49.94426640657657
3 49.74834956533107 49.74834956533107 49.74834956533107
5 48.18066872717056 48.18066872717056 48.18066872717056
7 49.08976773383554 49.08976773383554 49.08976773383554
9 52.9268808114962 52.9268808114962 52.9268808114962
11 63.57446808510638 63.57446808510638 63.57446808510638
13 91.66666666666667 91.66666666666667 91.66666666666667
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_short_self_attention_ground/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "runs/ablation_toy_short_self_attention_ground/plots/terrain_accuracy_by_boundary_distance.png"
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
