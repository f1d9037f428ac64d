# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 96.99637954572229 96.90312432038301 97.08963477106157
2 97.1404267150163 97.06439679804532 97.21645663198728
3 96.90736379206453 96.67077382293222 97.14395376119684
4 97.05186746376462 96.79005388953856 97.31368103799069
5 97.2963676345101 97.20985964501011 97.3828756240101
6 97.37114716705646 97.24153801084819 97.50075632326474
7 97.4858232905223 97.38223263511172 97.58941394593289
8 97.63581937163497 97.57304599977678 97.69859274349315
9 97.65665486149591 97.38571636648058 97.92759335651124
10 97.83970146703213 97.62525590039382 98.05414703367043
11 97.78712303847091 97.61205792202416 97.96218815491765
12 97.80204764723676 97.66453459447887 97.93956069999466
13 97.85893674063351 97.66184731222287 98.05602616904415
14 97.85774015123444 97.57125810922449 98.14422219324439
15 97.97357468718319 97.76041603551812 98.18673333884826
EOD
$d1_0 << EOD
1 76.95412060560288 67.78618249869598 86.12205871250978
2 81.19634637542238 78.76062836496405 83.63206438588071
3 76.99060441298076 67.69363935518368 86.28756947077784
4 80.68546845406745 79.41738939081347 81.95354751732143
5 78.61533263393457 69.16336903970112 88.06729622816802
6 75.31760376043732 71.76904816913276 78.86615935174189
7 80.57649357615433 78.9036887578763 82.24929839443237
8 77.28131080796508 71.16884603848459 83.39377557744558
9 74.7760001203265 69.5500482992454 80.0019519414076
10 74.82967269401219 70.9911308103713 78.66821457765307
11 73.49450038743807 68.56233002814974 78.42667074672639
12 81.65577060924777 77.45340619958648 85.85813501890905
13 73.472312023334 64.75441979614358 82.19020425052442
14 78.65223698426571 73.91010541547377 83.39436855305766
15 77.22451650984858 70.98499541677916 83.46403760291801
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_self_attention_ground/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_self_attention_ground/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
unset multiplot
unset output
