# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 90.00975405334185 88.27387008453755 91.74563802214615
3 72.76680671036827 64.22002141599125 81.31359200474529
5 66.40822829202928 61.51155010521324 71.30490647884531
7 77.09545149777364 74.4861244057739 79.70477858977338
9 81.89732328189669 80.31715359891274 83.47749296488064
11 90.27777777777779 88.08175162488308 92.47380393067249
EOD
$d0_1 << EOD
1 91.84181285571508 89.78166849320819 93.90195721822197
3 81.40952162339497 78.62044899069792 84.19859425609201
5 76.33469934498612 72.33509078101086 80.33430790896138
7 81.47703034992885 80.5760704296909 82.3779902701668
9 84.92849270992373 81.9910509693733 87.86593445047416
11 87.6736111111111 82.15397899161547 93.19324323060673
EOD
$d0_2 << EOD
1 91.63321176923394 89.94466066146781 93.32176287700007
3 77.79369172346064 74.87184794176603 80.71553550515524
5 62.20794391678467 56.84265562285862 67.57323221071073
7 71.61919449805293 67.98777079259527 75.2506182035106
9 80.54327196856137 79.01869712378581 82.06784681333693
11 89.00462962962963 85.67660530808784 92.33265395117142
EOD
$d0_3 << EOD
1 56.82559170224217 56.82559170224217 56.82559170224217
3 50.49880172990303 50.49880172990303 50.49880172990303
5 47.381489670447145 47.381489670447145 47.381489670447145
7 50.72584102500622 50.72584102500622 50.72584102500622
9 51.10461867855853 51.10461867855853 51.10461867855853
11 70.65972222222223 70.65972222222223 70.65972222222223
EOD
$d0_4 << EOD
1 9.704702595728659 9.704702595728659 9.704702595728659
3 31.477156832883498 31.477156832883498 31.477156832883498
5 45.52247810975525 45.52247810975525 45.52247810975525
7 65.79197550049496 65.79197550049496 65.79197550049496
9 79.77928644956593 79.77928644956593 79.77928644956593
11 90.6442901234568 90.6442901234568 90.6442901234568
EOD
$d0_5 << EOD
1 56.82559170224217 56.82559170224217 56.82559170224217
3 50.49880172990303 50.49880172990303 50.49880172990303
5 47.381489670447145 47.381489670447145 47.381489670447145
7 50.72584102500622 50.72584102500622 50.72584102500622
9 51.10461867855853 51.10461867855853 51.10461867855853
11 70.65972222222223 70.65972222222223 70.65972222222223
EOD
$d1_0 << EOD
1 47.00673875568092 42.58592687247361 51.427550638888235
3 27.893569844789358 26.887396697054243 28.899742992524473
5 49.18101637967241 48.581148389034624 49.78088437031019
7 66.4051684356253 65.3092439236698 67.5010929475808
9 78.06558013193636 76.23323886075899 79.89792140311373
11 85.06944444444444 80.806664096327 89.33222479256189
EOD
$d1_1 << EOD
1 40.83999373139007 37.97362085699947 43.706366605780666
3 26.47450110864745 25.78464083431911 27.164361382975788
5 47.648047039059215 47.08723635841073 48.2088577197077
7 65.79756960467621 64.84581975771077 66.74931945164165
9 77.81334885525806 76.8028764737454 78.82382123677071
11 83.36805555555556 80.65998932941093 86.07612178170018
EOD
$d1_2 << EOD
1 70.6707412631249 67.54996258278592 73.79151994346387
3 42.579453067257944 37.65506788679214 47.50383824772375
5 48.41803163936721 47.65534878761162 49.18071449112279
7 65.94370096908166 65.59837033809191 66.28903160007141
9 78.91928599146293 78.47080073263486 79.367771250291
11 88.05555555555554 87.1651488652875 88.94596224582358
EOD
$d1_3 << EOD
1 49.78843441466855 49.78843441466855 49.78843441466855
3 50.421286031042136 50.421286031042136 50.421286031042136
5 50.146997060058794 50.146997060058794 50.146997060058794
7 51.453622519612374 51.453622519612374 51.453622519612374
9 51.74621653084983 51.74621653084983 51.74621653084983
11 50.208333333333336 50.208333333333336 50.208333333333336
EOD
$d1_4 << EOD
1 11.377527033380348 11.377527033380348 11.377527033380348
3 28.07095343680709 28.07095343680709 28.07095343680709
5 48.00503989920202 48.00503989920202 48.00503989920202
7 66.0359944623904 66.0359944623904 66.0359944623904
9 80.9080325960419 80.9080325960419 80.9080325960419
11 90.20833333333333 90.20833333333333 90.20833333333333
EOD
$d1_5 << EOD
1 49.78843441466855 49.78843441466855 49.78843441466855
3 50.421286031042136 50.421286031042136 50.421286031042136
5 50.146997060058794 50.146997060058794 50.146997060058794
7 51.453622519612374 51.453622519612374 51.453622519612374
9 51.74621653084983 51.74621653084983 51.74621653084983
11 50.208333333333336 50.208333333333336 50.208333333333336
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/toy_swap/plots/terrain_accuracy_by_boundary_distance.svg"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d0_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "majority class", \
  $d0_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#ff7f0e' title "constant class (oracle)", \
  $d0_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#8c564b' title "scenery only"
set title "terrain accuracy by distance to the next boundary (test)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d1_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "majority class", \
  $d1_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#ff7f0e' title "constant class (oracle)", \
  $d1_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#8c564b' title "scenery only"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/toy_swap/plots/terrain_accuracy_by_boundary_distance.png"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d0_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "majority class", \
  $d0_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#ff7f0e' title "constant class (oracle)", \
  $d0_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#8c564b' title "scenery only"
set title "terrain accuracy by distance to the next boundary (test)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d1_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "majority class", \
  $d1_4 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#ff7f0e' title "constant class (oracle)", \
  $d1_5 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#8c564b' title "scenery only"
unset multiplot
unset output
