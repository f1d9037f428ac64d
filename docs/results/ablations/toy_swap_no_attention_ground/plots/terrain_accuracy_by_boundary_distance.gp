# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 86.43672009699925 84.98172841356595 87.89171178043256
3 65.04096605482209 63.247925468024356 66.83400664161984
5 65.31951502906718 57.855415792773705 72.78361426536065
7 70.68078687101091 69.73497653278318 71.62659720923864
9 82.77080176325164 82.10515065867651 83.43645286782677
11 90.30092592592592 89.98778358197988 90.61406826987196
EOD
$d0_1 << EOD
1 54.343345650412054 54.343345650412054 54.343345650412054
3 51.101127681053335 51.101127681053335 51.101127681053335
5 51.38264793102087 51.38264793102087 51.38264793102087
7 51.384985415526536 51.384985415526536 51.384985415526536
9 48.442642939518755 48.442642939518755 48.442642939518755
11 62.98611111111111 62.98611111111111 62.98611111111111
EOD
$d0_2 << EOD
1 10.996464835365686 10.996464835365686 10.996464835365686
3 30.12291279442344 30.12291279442344 30.12291279442344
5 50.333988902514314 50.333988902514314 50.333988902514314
7 68.10816747273758 68.10816747273758 68.10816747273758
9 82.356820260361 82.356820260361 82.356820260361
11 90.30092592592592 90.30092592592592 90.30092592592592
EOD
$d0_3 << EOD
1 54.343345650412054 54.343345650412054 54.343345650412054
3 51.101127681053335 51.101127681053335 51.101127681053335
5 51.38264793102087 51.38264793102087 51.38264793102087
7 51.384985415526536 51.384985415526536 51.384985415526536
9 48.442642939518755 48.442642939518755 48.442642939518755
11 62.98611111111111 62.98611111111111 62.98611111111111
EOD
$d1_0 << EOD
1 57.68402381857342 53.32972952875669 62.03831810839016
3 30.375586854460096 29.667557223856544 31.083616485063647
5 50.18788682581786 49.87275469873158 50.50301895290414
7 65.93635889410537 65.59904754417377 66.27367024403696
9 78.62165963431785 78.29348335677449 78.94983591186121
11 85.13071895424837 84.3819320759876 85.87950583250912
EOD
$d1_1 << EOD
1 50.36107943747624 50.36107943747624 50.36107943747624
3 49.26056338028169 49.26056338028169 49.26056338028169
5 46.783819628647215 46.783819628647215 46.783819628647215
7 48.74804381846635 48.74804381846635 48.74804381846635
9 51.429910923581815 51.429910923581815 51.429910923581815
11 65.68627450980392 65.68627450980392 65.68627450980392
EOD
$d1_2 << EOD
1 9.464082098061574 9.464082098061574 9.464082098061574
3 28.098591549295776 28.098591549295776 28.098591549295776
5 48.01061007957559 48.01061007957559 48.01061007957559
7 66.15805946791862 66.15805946791862 66.15805946791862
9 82.55977496483825 82.55977496483825 82.55977496483825
11 89.70588235294117 89.70588235294117 89.70588235294117
EOD
$d1_3 << EOD
1 50.36107943747624 50.36107943747624 50.36107943747624
3 49.26056338028169 49.26056338028169 49.26056338028169
5 46.783819628647215 46.783819628647215 46.783819628647215
7 48.74804381846635 48.74804381846635 48.74804381846635
9 51.429910923581815 51.429910923581815 51.429910923581815
11 65.68627450980392 65.68627450980392 65.68627450980392
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_swap_no_attention_ground/plots/terrain_accuracy_by_boundary_distance.svg"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
set title "terrain accuracy by distance to the next boundary (test)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_toy_swap_no_attention_ground/plots/terrain_accuracy_by_boundary_distance.png"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
set title "terrain accuracy by distance to the next boundary (test)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
unset output
