# made by tcva: gnuplot friction_sweep.gp
$d0_0 << EOD
0.4 41.513896263290746 38.6912831218968 44.33650940468469
0.6 41.65536885061349 38.81206579836685 44.49867190286013
0.9 41.64097236673607 38.7985102232711 44.48343451020104
EOD
$d0_1 << EOD
0.4 60.13074731873917 55.623649999560946 64.63784463791738
0.6 63.46208709103909 58.852553443510644 68.07162073856753
0.9 63.53223985192622 58.92093632531736 68.14354337853507
EOD
$d0_2 << EOD
0.4 60.30138720578461 55.78656933048988 64.81620508107933
0.6 62.12346508909966 57.3330209653898 66.91390921280951
0.9 64.72079590448077 59.788379172985636 69.6532126359759
EOD
$d0_3 << EOD
0.4 28.017057037822727 25.380941272949368 30.653172802696087
0.6 32.98643596102735 30.755763107706088 35.217108814348606
0.9 33.50787748849829 30.542843308728447 36.472911668268125
EOD
$d0_4 << EOD
0.4 54.601750153994594 49.76350035801636 59.43999994997283
0.6 68.82155724427217 62.722982122645675 74.92013236589867
0.9 64.92408793941551 59.16164583945191 70.68653003937912
EOD
$d0_5 << EOD
0.4 54.04740618601442 48.71194276308053 59.38286960894831
0.6 71.54266536360518 66.01510564939639 77.07022507781397
0.9 73.80923373798375 68.20955429332528 79.40891318264221
EOD
$d1_0 << EOD
0.4 41.204527858078535 38.547554823203605 43.861500892953465
0.6 42.14921665018874 39.53422733797723 44.764205962400254
0.9 42.13955832019391 39.52357541484129 44.75554122554654
EOD
$d1_1 << EOD
0.4 57.05219786044308 53.37365246972146 60.7307432511647
0.6 63.88748756752744 60.39942824225687 67.375546892798
0.9 66.56050528002866 63.181157249252834 69.9398533108045
EOD
$d1_2 << EOD
0.4 57.08151524271519 53.38515406829974 60.77787641713064
0.6 63.32848937828188 59.85470435717498 66.80227439938878
0.9 65.23679004840062 61.823386560887904 68.65019353591335
EOD
$d1_3 << EOD
0.4 32.79532197330441 30.64377351479137 34.94687043181745
0.6 34.61484513838727 32.552116884539416 36.67757339223512
0.9 38.259044655691 35.682482288008174 40.835607023373825
EOD
$d1_4 << EOD
0.4 55.30405025441432 51.99540386401835 58.61269664481029
0.6 73.01049951556166 69.17529943063727 76.84569960048606
0.9 76.44987761566358 72.51467149460493 80.38508373672224
EOD
$d1_5 << EOD
0.4 61.380472584184496 57.76307057710415 64.99787459126483
0.6 74.52464193601894 70.97775957859272 78.07152429344515
0.9 74.96516243325206 71.37770266222401 78.55262220428011
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_dirt_friction/plots/friction_sweep.svg"
set multiplot layout 1,2
set title "route on train" noenhanced
set xlabel "μ of dirt"
set ylabel "route [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#1f77b4' title "to the goal, never lock", \
  $d0_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "to the goal, always lock", \
  $d0_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "to the goal, expert lock", \
  $d0_3 using 1:3:4 with filledcurves fc rgb '#9467bd' fs transparent solid 0.18 noborder notitle, \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#9467bd' title "no-attention", \
  $d0_4 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.18 noborder notitle, \
  $d0_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "self-attention", \
  $d0_5 using 1:3:4 with filledcurves fc rgb '#8c564b' fs transparent solid 0.18 noborder notitle, \
  $d0_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#8c564b' title "trajectory attention"
set title "route on test" noenhanced
set xlabel "μ of dirt"
set ylabel "route [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#1f77b4' title "to the goal, never lock", \
  $d1_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "to the goal, always lock", \
  $d1_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "to the goal, expert lock", \
  $d1_3 using 1:3:4 with filledcurves fc rgb '#9467bd' fs transparent solid 0.18 noborder notitle, \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#9467bd' title "no-attention", \
  $d1_4 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.18 noborder notitle, \
  $d1_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "self-attention", \
  $d1_5 using 1:3:4 with filledcurves fc rgb '#8c564b' fs transparent solid 0.18 noborder notitle, \
  $d1_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#8c564b' title "trajectory attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_dirt_friction/plots/friction_sweep.png"
set multiplot layout 1,2
set title "route on train" noenhanced
set xlabel "μ of dirt"
set ylabel "route [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#1f77b4' title "to the goal, never lock", \
  $d0_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "to the goal, always lock", \
  $d0_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "to the goal, expert lock", \
  $d0_3 using 1:3:4 with filledcurves fc rgb '#9467bd' fs transparent solid 0.18 noborder notitle, \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#9467bd' title "no-attention", \
  $d0_4 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.18 noborder notitle, \
  $d0_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "self-attention", \
  $d0_5 using 1:3:4 with filledcurves fc rgb '#8c564b' fs transparent solid 0.18 noborder notitle, \
  $d0_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#8c564b' title "trajectory attention"
set title "route on test" noenhanced
set xlabel "μ of dirt"
set ylabel "route [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#1f77b4' title "to the goal, never lock", \
  $d1_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "to the goal, always lock", \
  $d1_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "to the goal, expert lock", \
  $d1_3 using 1:3:4 with filledcurves fc rgb '#9467bd' fs transparent solid 0.18 noborder notitle, \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#9467bd' title "no-attention", \
  $d1_4 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.18 noborder notitle, \
  $d1_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "self-attention", \
  $d1_5 using 1:3:4 with filledcurves fc rgb '#8c564b' fs transparent solid 0.18 noborder notitle, \
  $d1_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#8c564b' title "trajectory attention"
unset multiplot
unset output
