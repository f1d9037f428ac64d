# made by tcva: gnuplot terrain_calibration.gp
$d0_0 << EOD
0.026319276646046948 0.022054556006964595 0.022054556006964595 0.022054556006964595
0.14350219130984582 0.1592350832030891 0.1592350832030891 0.1592350832030891
0.24341918520750622 0.3083617101778282 0.3083617101778282 0.3083617101778282
0.34798818375125073 0.3254769921436588 0.3254769921436588 0.3254769921436588
0.4487949476094707 0.4548335974643423 0.4548335974643423 0.4548335974643423
0.5521207235076211 0.47303543913713403 0.47303543913713403 0.47303543913713403
0.6541898874603972 0.576530612244898 0.576530612244898 0.576530612244898
0.7597736486294527 0.6619749776586238 0.6619749776586238 0.6619749776586238
0.8532981050614528 0.8187221396731055 0.8187221396731055 0.8187221396731055
0.9706303001574027 0.9694021855581744 0.9694021855581744 0.9694021855581744
EOD
$d0_1 << EOD
0 0 0 0
1 1 1 1
EOD
$d1_0 << EOD
0.029142259328436008 0.0666495409194869 0.0666495409194869 0.0666495409194869
0.14465899878597027 0.2162437409827718 0.2162437409827718 0.2162437409827718
0.24327338651586355 0.33306639487478157 0.33306639487478157 0.33306639487478157
0.3480165367549323 0.4050311806362964 0.4050311806362964 0.4050311806362964
0.4489025019737806 0.5121586740931938 0.5121586740931938 0.5121586740931938
0.5525440866865258 0.6188065099457505 0.6188065099457505 0.6188065099457505
0.6540303350772588 0.7115874549767197 0.7115874549767197 0.7115874549767197
0.7614269151851979 0.7671812222457179 0.7671812222457179 0.7671812222457179
0.8503643003139286 0.8243734486347987 0.8243734486347987 0.8243734486347987
0.9700743042346776 0.9623723978782391 0.9623723978782391 0.9623723978782391
EOD
$d1_1 << EOD
0 0 0 0
1 1 1 1
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_paper_trajectory/plots/terrain_calibration.svg"
set multiplot layout 1,2
set title "terrain calibration (validation)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
set title "terrain calibration (test)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_paper_trajectory/plots/terrain_calibration.png"
set multiplot layout 1,2
set title "terrain calibration (validation)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
set title "terrain calibration (test)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
unset multiplot
unset output
