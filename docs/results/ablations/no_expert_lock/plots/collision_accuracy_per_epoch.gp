# made by tcva: gnuplot collision_accuracy_per_epoch.gp
$d0_0 << EOD
1 99.9057536261867 99.9057536261867 99.9057536261867
2 99.90207571891594 99.90207571891594 99.90207571891594
3 99.9057536261867 99.9057536261867 99.9057536261867
EOD
$d1_0 << EOD
1 99.90826262102065 99.90826262102065 99.90826262102065
2 99.9061463123782 99.9061463123782 99.9061463123782
3 99.90826262102065 99.90826262102065 99.90826262102065
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_no_expert_lock/plots/collision_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "collision accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
set title "collision accuracy per epoch (test)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_no_expert_lock/plots/collision_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "collision accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
set title "collision accuracy per epoch (test)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
unset multiplot
unset output
