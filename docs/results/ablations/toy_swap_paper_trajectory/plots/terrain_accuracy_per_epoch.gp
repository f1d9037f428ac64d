# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 69.1852668684741 65.07481703421631 73.2957167027319
2 73.03945130788564 71.40954700988175 74.66935560588954
3 88.89333126325339 75.10678117839396 102.67988134811281
4 96.6360111879881 96.08606638384673 97.18595599212948
5 97.14977927993543 96.99429715637335 97.30526140349751
6 97.22907747620597 97.06613783337427 97.39201711903767
7 97.22756245027131 97.09851034085635 97.35661455968626
8 97.3064987543322 97.1649971381532 97.4480003705112
9 97.39876301947457 97.28421763214601 97.51330840680313
10 97.45414442711503 97.2615823195433 97.64670653468676
11 97.52142159697244 97.34290668200833 97.69993651193656
12 97.57417672579659 97.29798653604217 97.850366915551
13 97.60077386969733 97.40844914344834 97.79309859594633
14 97.63665045286308 97.50711424934575 97.76618665638041
15 97.70494521829501 97.51406745616352 97.8958229804265
EOD
$d1_0 << EOD
1 32.08663511802453 27.264922705410157 36.908347530638906
2 26.6309233364267 24.976544675134505 28.285301997718896
3 66.91138778993836 31.993800256288942 101.82897532358777
4 81.94740115089432 74.45184121498724 89.4429610868014
5 85.06657710993628 78.78726188229658 91.34589233757598
6 84.9381944195603 79.25106933338215 90.62531950573846
7 85.3956133909392 79.82978218298308 90.96144459889533
8 82.2811814054328 74.98640870513404 89.57595410573157
9 81.43073958012295 73.26713846039155 89.59434069985434
10 82.027629342441 74.94239184392286 89.11286684095914
11 80.9153484015999 72.221721051917 89.6089757512828
12 80.96503357597648 79.0391131081504 82.89095404380255
13 81.47937451389663 76.4256525136689 86.53309651412437
14 84.04155473867955 75.98668101668363 92.09642846067547
15 80.0972142576764 69.88784971612102 90.30657879923177
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_paper_trajectory/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_paper_trajectory/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
unset multiplot
unset output
