# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 86.30165231079054 83.37860388163864 89.22470073994245
3 63.88772711035541 60.25561795479956 67.51983626591125
5 56.26107400463818 53.28501335923365 59.23713465004271
7 71.63934054570332 69.35748507143215 73.92119601997449
9 83.32485460259245 81.64169623071396 85.00801297447094
11 89.62876427829697 87.5439454156476 91.71358314094634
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
1 61.477791614777914 52.993690523323885 69.96189270623194
3 36.55000566315551 36.0167059749918 37.08330535131922
5 51.27651923768428 49.358893689180384 53.19414478618818
7 69.57671957671958 68.72491098491425 70.42852816852492
9 77.03703703703705 74.649499797532 79.4245742765421
11 79.81481481481482 76.97749010258435 82.65213952704529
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
set output "/work/runs_t1/ablation_toy_swap_no_attention_ground/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "/work/runs_t1/ablation_toy_swap_no_attention_ground/plots/terrain_accuracy_by_boundary_distance.png"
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
