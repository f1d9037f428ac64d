# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 91.56412659074347 90.37106854065546 92.75718464083148
3 80.67122078554728 77.98659407743077 83.35584749366379
5 71.31748889602783 66.41456192917491 76.22041586288074
7 75.33555218656505 72.10012296739943 78.57098140573068
9 84.4735726958137 82.6992792759055 86.2478661157219
11 90.24316372447213 88.80204195104541 91.68428549789884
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
1 66.61131866611318 59.03441441205714 74.18822292016921
3 40.12911994563371 38.21540906009804 42.04283083116938
5 50.269687162891046 50.020560833143634 50.51881349263846
7 69.0602166792643 68.96510664606613 69.15532671246247
9 79.63824289405684 78.6202730954216 80.6562126926921
11 85.64814814814815 84.9490894041416 86.3472068921547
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
set output "/work/runs_t1/ablation_toy_swap_self_attention_ground/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "/work/runs_t1/ablation_toy_swap_self_attention_ground/plots/terrain_accuracy_by_boundary_distance.png"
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
