# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 90.88271893543389 89.98163324495312 91.78380462591466
3 68.97266476145052 64.45081823323663 73.4945112896644
5 65.15642256307967 60.396025860841085 69.91681926531825
7 75.84165647071673 71.19170385478013 80.49160908665333
9 83.28070884645548 81.62237312254176 84.9390445703692
11 89.28154205607477 87.67364140087608 90.88944271127346
EOD
$d0_1 << EOD
1 50.34569780028888 50.34569780028888 50.34569780028888
3 53.18693848507544 53.18693848507544 53.18693848507544
5 49.8750393573681 49.8750393573681 49.8750393573681
7 43.451445460260906 43.451445460260906 43.451445460260906
9 48.1442200669556 48.1442200669556 48.1442200669556
11 51.59765489788854 51.59765489788854 51.59765489788854
EOD
$d0_2 << EOD
1 10.274443494102696 10.274443494102696 10.274443494102696
3 27.91292865449826 27.91292865449826 27.91292865449826
5 49.16026959597364 49.16026959597364 49.16026959597364
7 69.27017475602244 69.27017475602244 69.27017475602244
9 82.72021669713881 82.72021669713881 82.72021669713881
11 89.28154205607477 89.28154205607477 89.28154205607477
EOD
$d0_3 << EOD
1 50.34569780028888 50.34569780028888 50.34569780028888
3 53.18693848507544 53.18693848507544 53.18693848507544
5 49.8750393573681 49.8750393573681 49.8750393573681
7 43.451445460260906 43.451445460260906 43.451445460260906
9 48.1442200669556 48.1442200669556 48.1442200669556
11 51.59765489788854 51.59765489788854 51.59765489788854
EOD
$d1_0 << EOD
1 62.32184862321849 51.262899478585986 73.38079776785099
3 32.370596896590776 29.85286724807147 34.88832654511008
5 49.2748411842263 48.783996278809944 49.76568608964265
7 68.22877299067775 67.92096770665482 68.53657827470069
9 80 77.69634221312428 82.30365778687572
11 87.5925925925926 85.47102977085378 89.71415541433142
EOD
$d1_1 << EOD
1 55.458696554586965 55.458696554586965 55.458696554586965
3 54.196398233095486 54.196398233095486 54.196398233095486
5 50.7371449119022 50.7371449119022 50.7371449119022
7 45.200302343159485 45.200302343159485 45.200302343159485
9 46.09819121447028 46.09819121447028 46.09819121447028
11 57.49999999999999 57.49999999999999 57.49999999999999
EOD
$d1_2 << EOD
1 8.67579908675799 8.67579908675799 8.67579908675799
3 29.79952429493714 29.79952429493714 29.79952429493714
5 48.651564185544764 48.651564185544764 48.651564185544764
7 68.44293272864701 68.44293272864701 68.44293272864701
9 83.66925064599484 83.66925064599484 83.66925064599484
11 90.83333333333333 90.83333333333333 90.83333333333333
EOD
$d1_3 << EOD
1 55.458696554586965 55.458696554586965 55.458696554586965
3 54.196398233095486 54.196398233095486 54.196398233095486
5 50.7371449119022 50.7371449119022 50.7371449119022
7 45.200302343159485 45.200302343159485 45.200302343159485
9 46.09819121447028 46.09819121447028 46.09819121447028
11 57.49999999999999 57.49999999999999 57.49999999999999
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_paper_trajectory/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "/work/runs_t1/ablation_toy_swap_paper_trajectory/plots/terrain_accuracy_by_boundary_distance.png"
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
