# made by tcva: gnuplot tune_trace.gp
$d0_0 << EOD
0 182 182 182
1 179.66666666666666 179.66666666666666 179.66666666666666
2 189.33333333333334 189.33333333333334 189.33333333333334
3 172 172 172
4 197 197 197
5 193.33333333333334 193.33333333333334 193.33333333333334
EOD
$d0_1 << EOD
0 182 182 182
1 182 182 182
2 189.33333333333334 189.33333333333334 189.33333333333334
3 189.33333333333334 189.33333333333334 189.33333333333334
4 197 197 197
5 197 197 197
EOD
$d0_2 << EOD
0 207.33333333333334 207.33333333333334 207.33333333333334
1 209.66666666666666 209.66666666666666 209.66666666666666
2 207.66666666666666 207.66666666666666 207.66666666666666
3 179.33333333333334 179.33333333333334 179.33333333333334
4 204.33333333333334 204.33333333333334 204.33333333333334
5 205.66666666666666 205.66666666666666 205.66666666666666
EOD
$d0_3 << EOD
0 207.33333333333334 207.33333333333334 207.33333333333334
1 209.66666666666666 209.66666666666666 209.66666666666666
2 209.66666666666666 209.66666666666666 209.66666666666666
3 209.66666666666666 209.66666666666666 209.66666666666666
4 209.66666666666666 209.66666666666666 209.66666666666666
5 209.66666666666666 209.66666666666666 209.66666666666666
EOD
$d0_4 << EOD
0 205 205 205
1 205.66666666666666 205.66666666666666 205.66666666666666
2 209.33333333333334 209.33333333333334 209.33333333333334
3 176.33333333333334 176.33333333333334 176.33333333333334
4 213.33333333333334 213.33333333333334 213.33333333333334
5 217.66666666666666 217.66666666666666 217.66666666666666
EOD
$d0_5 << EOD
0 205 205 205
1 205.66666666666666 205.66666666666666 205.66666666666666
2 209.33333333333334 209.33333333333334 209.33333333333334
3 209.33333333333334 209.33333333333334 209.33333333333334
4 213.33333333333334 213.33333333333334 213.33333333333334
5 217.66666666666666 217.66666666666666 217.66666666666666
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/offroad/plots/tune_trace.svg"
set multiplot layout 1,1
set title "NLopt trace on the train world" noenhanced
set xlabel "evaluation"
set ylabel "objective (mean return of the tuning episodes)"
set autoscale y
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "no-attention, best so far", \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "self-attention", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "self-attention, best so far", \
  $d0_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "trajectory attention", \
  $d0_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#8c564b' title "trajectory attention, best so far"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/offroad/plots/tune_trace.png"
set multiplot layout 1,1
set title "NLopt trace on the train world" noenhanced
set xlabel "evaluation"
set ylabel "objective (mean return of the tuning episodes)"
set autoscale y
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "no-attention, best so far", \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "self-attention", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "self-attention, best so far", \
  $d0_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "trajectory attention", \
  $d0_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#8c564b' title "trajectory attention, best so far"
unset multiplot
unset output
