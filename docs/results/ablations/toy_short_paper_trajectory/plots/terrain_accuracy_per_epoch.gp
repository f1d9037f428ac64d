# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 53.83656786184854 53.68560003147896 53.987535692218124
2 61.26921299523341 48.26618510787213 74.27224088259469
3 63.29259121657458 46.785044209785504 79.80013822336366
4 63.33603698528785 46.833384475464726 79.83868949511097
5 65.20655229990513 45.3542890792349 85.05881552057535
6 65.52370137819075 45.149213552558216 85.89818920382328
7 74.20830191926593 55.82191046324867 92.5946933752832
8 75.09813600659221 56.20134874284625 93.99492327033818
9 76.05708078873043 56.30065072720378 95.81351085025707
10 76.19812471403418 56.44809483965243 95.94815458841593
11 77.50422865740991 56.69209707571865 98.31636023910117
12 77.88462802128089 56.85532349216109 98.91393255040069
13 78.01572593425753 56.84464764012962 99.18680422838544
14 88.29495324850893 83.3035105935528 93.28639590346506
15 88.56296097919426 83.63778120330319 93.48814075508533
EOD
$d1_0 << EOD
1 44.92553341793329 43.65166199191149 46.19940484395509
2 53.448525988003816 39.073627401224954 67.82342457478268
3 56.6884134649657 36.71170051237165 76.66512641755975
4 57.035963047240614 36.42888831900364 77.64303777547758
5 59.099307398975604 35.18990219423753 83.00871260371368
6 58.62564748941215 35.635390157961396 81.61590482086291
7 69.58295871482113 47.213025202281294 91.95289222736096
8 70.02371567405909 47.45744680249755 92.58998454562064
9 71.21041457795233 47.55542970577536 94.8653994501293
10 71.15293658547861 47.439426795125726 94.8664463758315
11 72.8315714696573 48.099055670534305 97.5640872687803
12 72.71236084801355 47.97954763301287 97.44517406301422
13 73.16005791111873 48.30605748788016 98.01405833435729
14 86.19447128149545 82.29347446549178 90.09546809749912
15 86.47652837026027 82.6498411793014 90.30321556121913
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_paper_trajectory/plots/terrain_accuracy_per_epoch.svg"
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
set output "/work/runs_t1/ablation_toy_short_paper_trajectory/plots/terrain_accuracy_per_epoch.png"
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
