# made by tcva: gnuplot friction_sweep.gp
$d0_0 << EOD
0.05 16.266989096748212 15.07385044191126 17.460127751585166
0.1 24.345167850198397 22.961140674421024 25.72919502597577
0.15 42.93844415664916 41.29564303925147 44.58124527404685
0.2 85.27694923777865 82.51257851619283 88.04131995936447
0.3 87.57188754054961 84.92798649484189 90.21578858625733
0.9 87.57549492264579 84.93176197095326 90.21922787433832
EOD
$d0_1 << EOD
0.05 26.932660927670522 25.45362094250163 28.411700912839414
0.1 37.16725386981439 35.42009302855222 38.91441471107655
0.15 59.040725914523165 56.54328768542395 61.53816414362238
0.2 89.50158368219866 87.06977829320395 91.93338907119336
0.3 90.13613666407475 87.75903620082264 92.51323712732687
0.9 90.13618729567123 87.75912263129354 92.51325196004893
EOD
$d0_2 << EOD
0.05 24.98456425025019 23.64562292115739 26.323505579342992
0.1 36.93375099122802 35.289796195351826 38.57770578710421
0.15 58.19567538101431 55.614512301633766 60.776838460394856
0.2 88.14613618932286 85.53567709131508 90.75659528733064
0.3 88.36356147381555 85.7518931632076 90.9752297844235
0.9 88.15229310099859 85.54278744725042 90.76179875474676
EOD
$d1_0 << EOD
0.05 15.901561847943356 15.156203718579325 16.646919977307387
0.1 25.938022021311287 25.043121682148087 26.832922360474488
0.15 44.4456521944388 43.16706309033329 45.72424129854431
0.2 92.07387238172149 90.83021513632049 93.31752962712248
0.3 94.38721378362264 93.33098822442908 95.4434393428162
0.9 94.3877769292994 93.33142455047329 95.44412930812553
EOD
$d1_1 << EOD
0.05 25.615109355478786 24.674319667844497 26.555899043113076
0.1 39.529816062306935 38.27641327323098 40.78321885138289
0.15 67.19488484776674 65.47575563019743 68.91401406533606
0.2 92.62392684586221 91.37666649974801 93.87118719197642
0.3 93.94830930477242 92.84957598692996 95.04704262261488
0.9 93.95053393621004 92.85249505127796 95.04857282114212
EOD
$d1_2 << EOD
0.05 25.063158385031556 24.134790027369696 25.991526742693416
0.1 39.48407106095989 38.23518060703505 40.732961514884735
0.15 66.76802952021741 65.01134524124194 68.52471379919288
0.2 92.74815679989658 91.5224818101067 93.97383178968646
0.3 94.24968052722502 93.18690930192747 95.31245175252258
0.9 94.0868578082397 92.99439081161266 95.17932480486674
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/lock_matters/plots/friction_sweep.svg"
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
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "to the goal, expert lock"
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
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "to the goal, expert lock"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/lock_matters/plots/friction_sweep.png"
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
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "to the goal, expert lock"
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
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "to the goal, expert lock"
unset multiplot
unset output
