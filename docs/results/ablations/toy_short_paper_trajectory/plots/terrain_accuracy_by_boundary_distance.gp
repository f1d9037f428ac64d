# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 77.87328655813104 56.120615423762715 99.62595769249937
3 72.39532094102013 53.0285110235337 91.76213085850657
5 63.168015464524196 50.873525252513325 75.46250567653507
7 62.89591966150328 48.863384846261184 76.92845447674537
9 70.94166323240216 52.363020479872944 89.52030598493138
11 73.18983180406832 51.12724462719443 95.25241898094221
13 87.5 81.60744349011212 93.39255650988788
EOD
$d0_1 << EOD
1 53.35629041502776 53.35629041502776 53.35629041502776
3 51.580854436898456 51.580854436898456 51.580854436898456
5 49.49061571279939 49.49061571279939 49.49061571279939
7 48.38097722586348 48.38097722586348 48.38097722586348
9 48.371317297355205 48.371317297355205 48.371317297355205
11 55.83552993932167 55.83552993932167 55.83552993932167
13 91.66666666666666 91.66666666666666 91.66666666666666
EOD
$d0_2 << EOD
1 9.749986406517205 9.749986406517205 9.749986406517205
3 29.132117676352028 29.132117676352028 29.132117676352028
5 49.31624917904856 49.31624917904856 49.31624917904856
7 66.98780632558744 66.98780632558744 66.98780632558744
9 81.80160833244774 81.80160833244774 81.80160833244774
11 89.6476583622886 89.6476583622886 89.6476583622886
13 91.66666666666666 91.66666666666666 91.66666666666666
EOD
$d0_3 << EOD
1 53.35629041502776 53.35629041502776 53.35629041502776
3 51.580854436898456 51.580854436898456 51.580854436898456
5 49.49061571279939 49.49061571279939 49.49061571279939
7 48.38097722586348 48.38097722586348 48.38097722586348
9 48.371317297355205 48.371317297355205 48.371317297355205
11 55.83552993932167 55.83552993932167 55.83552993932167
13 91.66666666666666 91.66666666666666 91.66666666666666
EOD
$d1_0 << EOD
1 74.47613641738802 53.403766712931755 95.54850612184428
3 69.26587301587301 51.5285459469782 87.00320008476783
5 59.833971902937414 49.83569167479508 69.83225213107974
7 62.86559499888367 50.21781953446104 75.5133704633063
9 70.70995769978278 53.84521966917561 87.57469573038995
11 77.83258594917787 62.07088668884323 93.5942852095125
EOD
$d1_1 << EOD
1 50.21285653469562 50.21285653469562 50.21285653469562
3 49.13359788359789 49.13359788359789 49.13359788359789
5 48.47480106100795 48.47480106100795 48.47480106100795
7 48.417615539182854 48.417615539182854 48.417615539182854
9 51.3547502000686 51.3547502000686 51.3547502000686
11 59.73094170403588 59.73094170403588 59.73094170403588
EOD
$d1_2 << EOD
1 11.196253724989356 11.196253724989356 11.196253724989356
3 31.01851851851852 31.01851851851852 31.01851851851852
5 49.108458591217214 49.108458591217214 49.108458591217214
7 66.68620227729404 66.68620227729404 66.68620227729404
9 81.54795930033154 81.54795930033154 81.54795930033154
11 90.4035874439462 90.4035874439462 90.4035874439462
EOD
$d1_3 << EOD
1 50.21285653469562 50.21285653469562 50.21285653469562
3 49.13359788359789 49.13359788359789 49.13359788359789
5 48.47480106100795 48.47480106100795 48.47480106100795
7 48.36738111185533 48.36738111185533 48.36738111185533
9 50.988910483594374 50.988910483594374 50.988910483594374
11 59.282511210762344 59.282511210762344 59.282511210762344
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_short_paper_trajectory/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "runs/ablation_toy_short_paper_trajectory/plots/terrain_accuracy_by_boundary_distance.png"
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
