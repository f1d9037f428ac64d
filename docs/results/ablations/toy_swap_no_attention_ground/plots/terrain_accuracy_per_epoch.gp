# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 97.06440688312392 96.91142545901776 97.21738830723008
2 97.16359522388471 97.01588825843629 97.31130218933313
3 97.31006809338398 97.12631482327497 97.49382136349298
4 97.31380651868376 97.17728838582941 97.45032465153811
5 97.5013112969237 97.31315847519623 97.68946411865117
6 97.29474781773705 97.06901411785894 97.52048151761515
7 97.51956729411508 97.30456834287953 97.73456624535062
8 97.66368943131802 97.4255899739624 97.90178888867364
9 97.7112044115902 97.53776577425438 97.88464304892602
10 97.80361812813446 97.72133290860423 97.8859033476647
11 97.57841701986176 97.36845921354347 97.78837482618005
12 97.78271507058115 97.66028737922858 97.90514276193372
13 97.69221270267145 97.55076561496125 97.83365979038166
14 97.75971369255713 97.66722127695803 97.85220610815622
15 97.3748264697454 96.97989495591835 97.76975798357245
EOD
$d1_0 << EOD
1 78.41273659045545 72.86920929318147 83.95626388772943
2 73.83224812519694 64.72139153809849 82.9431047122954
3 76.97542703688418 76.44988413432607 77.5009699394423
4 70.18410008530462 67.55630770699726 72.81189246361198
5 85.03510353570596 77.93515445119806 92.13505262021386
6 73.61436926857704 65.68459062633903 81.54414791081504
7 81.15431900393087 77.83020502017541 84.47843298768632
8 78.70118782951083 75.05758258234344 82.34479307667822
9 78.67000544112827 74.86368656944595 82.47632431281059
10 78.90253286782128 75.98168107973066 81.8233846559119
11 75.03260613525079 73.94644632257109 76.11876594793048
12 82.67882515507819 80.55470824938931 84.80294206076707
13 79.87538245501389 78.04604160910836 81.70472330091943
14 74.67230340273495 70.21179267228729 79.13281413318262
15 71.34341446342786 68.29206186612325 74.39476706073248
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_swap_no_attention_ground/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_toy_swap_no_attention_ground/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
unset multiplot
unset output
