# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 83.11232735821335 83.11232735821335 83.11232735821335
2 83.66468924478401 83.66468924478401 83.66468924478401
3 83.86855348222156 83.86855348222156 83.86855348222156
EOD
$d0_1 << EOD
1 85.02745739053776 85.02745739053776 85.02745739053776
2 85.76302159858949 85.76302159858949 85.76302159858949
3 86.63587275933 86.63587275933 86.63587275933
EOD
$d0_2 << EOD
1 84.759770790479 84.759770790479 84.759770790479
2 85.42370702321482 85.42370702321482 85.42370702321482
3 85.67761901263592 85.67761901263592 85.67761901263592
EOD
$d1_0 << EOD
1 81.37451410254049 81.37451410254049 81.37451410254049
2 81.01471969934231 81.01471969934231 81.01471969934231
3 81.26010943055581 81.26010943055581 81.26010943055581
EOD
$d1_1 << EOD
1 81.94423463090216 81.94423463090216 81.94423463090216
2 81.23201488550322 81.23201488550322 81.23201488550322
3 80.80847810467752 80.80847810467752 80.80847810467752
EOD
$d1_2 << EOD
1 83.97652954072328 83.97652954072328 83.97652954072328
2 84.74908347303844 84.74908347303844 84.74908347303844
3 85.02984469703948 85.02984469703948 85.02984469703948
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_dirt_friction/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d0_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention"
set title "terrain accuracy per epoch (test)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d1_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_dirt_friction/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d0_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention"
set title "terrain accuracy per epoch (test)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d1_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention"
unset multiplot
unset output
