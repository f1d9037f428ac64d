# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 92.7568905427362 92.4604437135506 93.0533373719218
3 83.81746896293767 80.51889701580902 87.11604091006632
5 77.2850181659752 72.74187496429806 81.82816136765234
7 76.71457032637937 75.4157238988286 78.01341675393014
9 83.22452148215365 82.3842670987711 84.06477586553619
11 89.42901234567903 85.76652954126365 93.0914951500944
EOD
$d0_1 << EOD
1 48.25168066783636 48.25168066783636 48.25168066783636
3 48.96278448239187 48.96278448239187 48.96278448239187
5 50.806888282891975 50.806888282891975 50.806888282891975
7 44.13775225333014 44.13775225333014 44.13775225333014
9 51.67800288611904 51.67800288611904 51.67800288611904
11 57.25308641975309 57.25308641975309 57.25308641975309
EOD
$d0_2 << EOD
1 8.973973108823946 8.973973108823946 8.973973108823946
3 28.15889980411488 28.15889980411488 28.15889980411488
5 48.549459343147724 48.549459343147724 48.549459343147724
7 65.92474457424206 65.92474457424206 65.92474457424206
9 82.15793452018322 82.15793452018322 82.15793452018322
11 91.2037037037037 91.2037037037037 91.2037037037037
EOD
$d0_3 << EOD
1 48.25168066783636 48.25168066783636 48.25168066783636
3 48.96278448239187 48.96278448239187 48.96278448239187
5 50.806888282891975 50.806888282891975 50.806888282891975
7 44.13775225333014 44.13775225333014 44.13775225333014
9 51.67800288611904 51.67800288611904 51.67800288611904
11 57.25308641975309 57.25308641975309 57.25308641975309
EOD
$d1_0 << EOD
1 58.03297010338084 55.57970564903908 60.486234557722604
3 42.55146888734675 39.645030437769854 45.45790733692365
5 54.39302481556003 53.67729998272547 55.10874964839459
7 69.69369369369369 69.5285558308124 69.85883155657498
9 79.4794035885772 78.83460445680196 80.12420272035244
11 86.96581196581197 86.59571563940837 87.33590829221556
EOD
$d1_1 << EOD
1 53.35289186923722 53.35289186923722 53.35289186923722
3 50.52047189451769 50.52047189451769 50.52047189451769
5 49.41649899396378 49.41649899396378 49.41649899396378
7 50.43243243243243 50.43243243243243 50.43243243243243
9 48.294162244124344 48.294162244124344 48.294162244124344
11 71.7948717948718 71.7948717948718 71.7948717948718
EOD
$d1_2 << EOD
1 12.238055322715843 12.238055322715843 12.238055322715843
3 32.16516308119361 32.16516308119361 32.16516308119361
5 51.227364185110666 51.227364185110666 51.227364185110666
7 68 68 68
9 83.32069749810462 83.32069749810462 83.32069749810462
11 91.02564102564104 91.02564102564104 91.02564102564104
EOD
$d1_3 << EOD
1 53.35289186923722 53.35289186923722 53.35289186923722
3 50.52047189451769 50.52047189451769 50.52047189451769
5 49.41649899396378 49.41649899396378 49.41649899396378
7 50.43243243243243 50.43243243243243 50.43243243243243
9 48.294162244124344 48.294162244124344 48.294162244124344
11 71.7948717948718 71.7948717948718 71.7948717948718
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_swap_self_attention_ground/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "runs/ablation_toy_swap_self_attention_ground/plots/terrain_accuracy_by_boundary_distance.png"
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
