# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 89.18525033590065 87.28688943776763 91.08361123403367
3 64.19277378494576 58.77097925473215 69.61456831515936
5 61.2202564139267 52.96344035239776 69.47707247545563
7 73.1644567948703 70.25702398176762 76.07188960797299
9 82.51526251526252 79.85476137311832 85.17576365740672
11 91.2037037037037 90.40182832982923 92.00557907757816
EOD
$d0_1 << EOD
1 54.39411871802949 54.39411871802949 54.39411871802949
3 53.38144217849109 53.38144217849109 53.38144217849109
5 49.8675558813726 49.8675558813726 49.8675558813726
7 49.52103909285216 49.52103909285216 49.52103909285216
9 47.328720662053996 47.328720662053996 47.328720662053996
11 78.70370370370371 78.70370370370371 78.70370370370371
EOD
$d0_2 << EOD
1 10.010625309504702 10.010625309504702 10.010625309504702
3 29.46368241505459 29.46368241505459 29.46368241505459
5 46.08049504424091 46.08049504424091 46.08049504424091
7 65.35167319789292 65.35167319789292 65.35167319789292
9 79.83312983312983 79.83312983312983 79.83312983312983
11 89.81481481481482 89.81481481481482 89.81481481481482
EOD
$d0_3 << EOD
1 54.39411871802949 54.39411871802949 54.39411871802949
3 53.38144217849109 53.38144217849109 53.38144217849109
5 49.8675558813726 49.8675558813726 49.8675558813726
7 49.52103909285216 49.52103909285216 49.52103909285216
9 47.328720662053996 47.328720662053996 47.328720662053996
11 78.70370370370371 78.70370370370371 78.70370370370371
EOD
$d1_0 << EOD
1 56.96328150843533 52.980367571235206 60.94619544563545
3 30.84243919633416 29.86306351854425 31.821814874124065
5 48.281786941580755 48.24742268041237 48.31615120274914
7 65.41445487954267 65.26722942933998 65.56168032974537
9 79.08596670064561 79.00811118425152 79.16382221703971
11 88.03561491374514 87.4989621168062 88.57226771068407
EOD
$d1_1 << EOD
1 55.93781012239497 55.93781012239497 55.93781012239497
3 51.63905534014804 51.63905534014804 51.63905534014804
5 49.34707903780069 49.34707903780069 49.34707903780069
7 49.69375255206207 49.69375255206207 49.69375255206207
9 49.28644240570846 49.28644240570846 49.28644240570846
11 56.92821368948247 56.92821368948247 56.92821368948247
EOD
$d1_2 << EOD
1 12.768772742308963 12.768772742308963 12.768772742308963
3 28.868523087768768 28.868523087768768 28.868523087768768
5 48.419243986254294 48.419243986254294 48.419243986254294
7 65.7411188240098 65.7411188240098 65.7411188240098
9 80.53007135575942 80.53007135575942 80.53007135575942
11 90.31719532554257 90.31719532554257 90.31719532554257
EOD
$d1_3 << EOD
1 55.93781012239497 55.93781012239497 55.93781012239497
3 51.63905534014804 51.63905534014804 51.63905534014804
5 49.34707903780069 49.34707903780069 49.34707903780069
7 49.69375255206207 49.69375255206207 49.69375255206207
9 49.28644240570846 49.28644240570846 49.28644240570846
11 56.92821368948247 56.92821368948247 56.92821368948247
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_swap_paper_trajectory/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "runs/ablation_toy_swap_paper_trajectory/plots/terrain_accuracy_by_boundary_distance.png"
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
