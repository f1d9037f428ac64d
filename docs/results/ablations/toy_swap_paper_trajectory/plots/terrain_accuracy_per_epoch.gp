# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 66.66535632352749 62.40914827445537 70.92156437259962
2 72.36595097622374 71.87446398910095 72.85743796334654
3 84.33258674852958 74.18200481119757 94.48316868586159
4 95.84587579609938 92.76008787031749 98.93166372188126
5 96.45942072461234 94.48926682183502 98.42957462738967
6 97.66788674528692 97.57371110703639 97.76206238353745
7 97.71895983830494 97.57973318826585 97.85818648834403
8 97.77627463822405 97.5751255620454 97.9774237144027
9 97.92178534479983 97.69947354262102 98.14409714697864
10 97.86024029947502 97.75728016632202 97.96320043262803
11 97.97421883371676 97.81713275440609 98.13130491302744
12 97.98323726466363 97.8634348677427 98.10303966158456
13 98.09346234294223 98.02200425897361 98.16492042691085
14 98.12025414994788 97.96991683025132 98.27059146964444
15 98.15941098373823 98.1084117133749 98.21041025410155
EOD
$d1_0 << EOD
1 32.01262806339279 28.908369446685903 35.116886680099675
2 26.96470742187799 25.465917087668213 28.463497756087765
3 37.105682719351535 13.275762421584894 60.935603017118176
4 79.13183548930446 63.092277181947686 95.17139379666125
5 81.24795401830295 69.49535762135774 93.00055041524816
6 83.7629082147662 79.68981570389964 87.83600072563276
7 87.57985423403784 83.3064100185919 91.85329844948377
8 89.13065653953682 88.06393633338347 90.19737674569016
9 83.4581774516239 76.48272801855936 90.43362688468844
10 85.34786551027895 82.56924930213205 88.12648171842585
11 84.32943260969294 82.33943643465555 86.31942878473033
12 82.73109495073523 77.73907172973102 87.72311817173943
13 85.11661168962453 83.97471139329144 86.25851198595763
14 82.13278612013778 79.06783333604467 85.19773890423089
15 85.3743090131265 82.19327251298407 88.55534551326895
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_swap_paper_trajectory/plots/terrain_accuracy_per_epoch.svg"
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
set output "runs/ablation_toy_swap_paper_trajectory/plots/terrain_accuracy_per_epoch.png"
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
