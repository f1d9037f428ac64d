# made by tcva: gnuplot friction_sweep.gp
$d0_0 << EOD
0.05 17.332495285120068 12.397619396042995 22.26737117419714
0.15 46.13593067273679 41.38575835396612 50.886102991507464
0.2 81.20055434146695 73.39490338780423 89.00620529512967
0.3 81.23805456553757 73.45422827296537 89.02188085810977
EOD
$d0_1 << EOD
0.05 24.58398798268545 20.160320757331153 29.007655208039747
0.15 61.326697072924446 54.71574842441865 67.93764572143024
0.2 87.71862173061731 81.28607201592311 94.15117144531152
0.3 87.71470896201888 81.28036949195642 94.14904843208133
EOD
$d0_2 << EOD
0.05 22.27637849975338 17.07151597077046 27.481241028736303
0.15 59.847476723751406 52.80253369182009 66.89241975568272
0.2 87.71221122183617 81.27705999362192 94.14736245005042
0.3 87.71244479957676 81.27706916991885 94.14782042923467
EOD
$d0_3 << EOD
0.05 53.54411275009886 46.68320425642676 60.40502124377096
0.15 72.65382513273667 61.618339796301 83.68931046917234
0.2 93.41311915180233 86.82623830360467 100
0.3 93.41544889494813 86.83089778989626 100
EOD
$d0_4 << EOD
0.05 34.80331690220047 29.779061508225467 39.827572296175475
0.15 90.68016212162976 84.21899525683362 97.1413289864259
0.2 100 100 100
0.3 100 100 100
EOD
$d1_0 << EOD
0.05 15.252707826290345 12.913948327556344 17.591467325024347
0.15 37.01170774962413 33.253985843017055 40.7694296562312
0.2 89.86963817430973 85.69094937136033 94.04832697725912
0.3 94.81790883927239 92.02201962692558 97.6137980516192
EOD
$d1_1 << EOD
0.05 20.89643953926472 18.201625681862637 23.5912533966668
0.15 56.34090881690989 51.454926001250456 61.22689163256932
0.2 88.01501996140185 82.70824159573262 93.32179832707108
0.3 94.82206693358789 92.02511342497839 97.6190204421974
EOD
$d1_2 << EOD
0.05 21.586583751700942 18.69877032274185 24.474397180660034
0.15 55.844322758615725 50.81271760912955 60.8759279081019
0.2 87.9979474824358 82.69072780665712 93.30516715821449
0.3 94.81714990174207 92.01916456685186 97.61513523663228
EOD
$d1_3 << EOD
0.05 40.98769145808679 35.651844861063594 46.32353805510999
0.15 74.43752828728915 69.07762776630217 79.79742880827614
0.2 94.05029347492912 91.44525003263614 96.6553369172221
0.3 95.60767428329534 93.38234856501657 97.8330000015741
EOD
$d1_4 << EOD
0.05 36.19531059225468 30.536300090742124 41.85432109376723
0.15 82.01996157627444 76.04797535658446 87.99194779596442
0.2 87.91311753074694 82.43508603261837 93.39114902887552
0.3 94.62856864911852 91.33760358680152 97.91953371143552
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_ice_friction/plots/friction_sweep.svg"
set multiplot layout 1,2
set title "route on train" noenhanced
set xlabel "μ of ice"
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
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#9467bd' title "trajectory attention", \
  $d0_4 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.18 noborder notitle, \
  $d0_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "trajectory attention, lock off"
set title "route on test" noenhanced
set xlabel "μ of ice"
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
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#9467bd' title "trajectory attention", \
  $d1_4 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.18 noborder notitle, \
  $d1_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "trajectory attention, lock off"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_ice_friction/plots/friction_sweep.png"
set multiplot layout 1,2
set title "route on train" noenhanced
set xlabel "μ of ice"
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
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#9467bd' title "trajectory attention", \
  $d0_4 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.18 noborder notitle, \
  $d0_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "trajectory attention, lock off"
set title "route on test" noenhanced
set xlabel "μ of ice"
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
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#9467bd' title "trajectory attention", \
  $d1_4 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.18 noborder notitle, \
  $d1_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#ff7f0e' title "trajectory attention, lock off"
unset multiplot
unset output
