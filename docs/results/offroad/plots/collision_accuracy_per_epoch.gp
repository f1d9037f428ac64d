# made by tcva: gnuplot collision_accuracy_per_epoch.gp
$d0_0 << EOD
1 99.77518443606944 99.77518443606944 99.77518443606944
2 99.77518443606944 99.77518443606944 99.77518443606944
3 99.77518443606944 99.77518443606944 99.77518443606944
4 99.77518443606944 99.77518443606944 99.77518443606944
5 99.77518443606944 99.77518443606944 99.77518443606944
6 99.77518443606944 99.77518443606944 99.77518443606944
7 99.77372931915079 99.77372931915079 99.77372931915079
8 99.77518443606944 99.77518443606944 99.77518443606944
EOD
$d0_1 << EOD
1 99.77518443606944 99.77518443606944 99.77518443606944
2 99.77518443606944 99.77518443606944 99.77518443606944
3 99.77518443606944 99.77518443606944 99.77518443606944
4 99.77518443606944 99.77518443606944 99.77518443606944
5 99.77518443606944 99.77518443606944 99.77518443606944
6 99.77591199452877 99.77591199452877 99.77591199452877
7 99.77227420223215 99.77227420223215 99.77227420223215
8 99.77882222836605 99.77882222836605 99.77882222836605
EOD
$d0_2 << EOD
1 99.77518443606944 99.77518443606944 99.77518443606944
2 99.77518443606944 99.77518443606944 99.77518443606944
3 99.77518443606944 99.77518443606944 99.77518443606944
4 99.77518443606944 99.77518443606944 99.77518443606944
5 99.77518443606944 99.77518443606944 99.77518443606944
6 99.77518443606944 99.77518443606944 99.77518443606944
7 99.77591199452877 99.77591199452877 99.77591199452877
8 99.77518443606944 99.77518443606944 99.77518443606944
EOD
$d1_0 << EOD
1 99.71632115477406 99.71632115477406 99.71632115477406
2 99.71632115477406 99.71632115477406 99.71632115477406
3 99.71632115477406 99.71632115477406 99.71632115477406
4 99.71632115477406 99.71632115477406 99.71632115477406
5 99.71632115477406 99.71632115477406 99.71632115477406
6 99.71632115477406 99.71632115477406 99.71632115477406
7 99.71588382870229 99.71588382870229 99.71588382870229
8 99.71632115477406 99.71632115477406 99.71632115477406
EOD
$d1_1 << EOD
1 99.71632115477406 99.71632115477406 99.71632115477406
2 99.71632115477406 99.71632115477406 99.71632115477406
3 99.71632115477406 99.71632115477406 99.71632115477406
4 99.71632115477406 99.71632115477406 99.71632115477406
5 99.71632115477406 99.71632115477406 99.71632115477406
6 99.71617537941681 99.71617537941681 99.71617537941681
7 99.71588382870229 99.71588382870229 99.71588382870229
8 99.69503795261426 99.69503795261426 99.69503795261426
EOD
$d1_2 << EOD
1 99.71632115477406 99.71632115477406 99.71632115477406
2 99.71632115477406 99.71632115477406 99.71632115477406
3 99.71632115477406 99.71632115477406 99.71632115477406
4 99.71632115477406 99.71632115477406 99.71632115477406
5 99.71632115477406 99.71632115477406 99.71632115477406
6 99.71632115477406 99.71632115477406 99.71632115477406
7 99.71369719834341 99.71369719834341 99.71369719834341
8 99.71209366941356 99.71209366941356 99.71209366941356
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/offroad/plots/collision_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "collision accuracy per epoch (validation)" noenhanced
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
set title "collision accuracy per epoch (test)" noenhanced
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
set output "runs/offroad/plots/collision_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "collision accuracy per epoch (validation)" noenhanced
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
set title "collision accuracy per epoch (test)" noenhanced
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
