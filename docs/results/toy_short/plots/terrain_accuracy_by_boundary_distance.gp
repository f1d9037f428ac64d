# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 87.88381642771371 86.55509277888738 89.21254007654004
3 80.84997533373321 78.19554503490696 83.50440563255947
5 69.98026367109286 66.81991670469239 73.14061063749332
7 73.42484941992923 70.61668922947342 76.23300961038504
9 83.79314059657283 82.50219883771905 85.0840823554266
11 88.68813381834214 87.37580087916605 90.00046675751823
EOD
$d0_1 << EOD
1 91.66374002341173 91.28492369010182 92.04255635672165
3 91.5586039527845 91.01648663780148 92.10072126776751
5 81.67024467144857 80.56905369306101 82.77143564983614
7 80.59711042951075 78.78119539097163 82.41302546804987
9 85.63412176736541 84.5118215527775 86.75642198195332
11 90.02369929453262 88.29738159479419 91.75001699427105
EOD
$d0_2 << EOD
1 90.71621003609259 90.05636364448922 91.37605642769596
3 90.8497585966831 90.19664713399793 91.50287005936828
5 78.92522077721047 76.85209988436031 80.99834167006063
7 75.61373232184359 73.89709063427873 77.33037400940844
9 83.54526717401157 82.72850318305747 84.36203116496567
11 88.42868165784832 87.67297373996024 89.18438957573639
EOD
$d0_3 << EOD
1 48.51690180126196 48.51690180126196 48.51690180126196
3 50.73886222193783 50.73886222193783 50.73886222193783
5 49.29368801214593 49.29368801214593 49.29368801214593
7 45.38829362776454 45.38829362776454 45.38829362776454
9 47.483400388192244 47.483400388192244 47.483400388192244
11 63.814484126984134 63.814484126984134 63.814484126984134
EOD
$d0_4 << EOD
1 11.322122159566314 11.322122159566314 11.322122159566314
3 29.729003635642766 29.729003635642766 29.729003635642766
5 48.752191912054165 48.752191912054165 48.752191912054165
7 66.22960341439351 66.22960341439351 66.22960341439351
9 82.39375145873854 82.39375145873854 82.39375145873854
11 89.30279982363315 89.30279982363315 89.30279982363315
EOD
$d0_5 << EOD
1 48.51690180126196 48.51690180126196 48.51690180126196
3 50.73886222193783 50.73886222193783 50.73886222193783
5 49.29368801214593 49.29368801214593 49.29368801214593
7 45.38829362776454 45.38829362776454 45.38829362776454
9 47.483400388192244 47.483400388192244 47.483400388192244
11 63.814484126984134 63.814484126984134 63.814484126984134
EOD
$d1_0 << EOD
1 72.26189571779484 68.59179938557166 75.93199205001802
3 63.33467237993216 60.386267314115685 66.28307744574863
5 57.181177916430336 56.10545452417874 58.25690130868193
7 71.28111718275652 70.23867816237517 72.32355620313787
9 82.87037037037038 82.02665916687701 83.71408157386375
11 86.30642361111113 83.17744755259477 89.43539966962749
EOD
$d1_1 << EOD
1 78.32560966345058 76.48255787555387 80.16866145134729
3 77.59440278521693 74.62863749974827 80.56016807068559
5 63.86840612592173 62.55817483282783 65.17863741901563
7 71.42600872109068 70.66802060802421 72.18399683415716
9 82.68400816070307 82.22824478616607 83.13977153524007
11 87.7170138888889 86.77117185591986 88.66285592185794
EOD
$d1_2 << EOD
1 89.3565296664894 88.56101997311745 90.15203935986133
3 86.80927512944118 85.99045698464482 87.62809327423753
5 74.66794290035922 72.5500556064197 76.78583019429874
7 73.18126621405311 72.0735001188532 74.28903230925302
9 83.29017576898933 82.89216277503711 83.68818876294155
11 90.03906249999999 89.5536106280649 90.52451437193507
EOD
$d1_3 << EOD
1 48.33244701055991 48.33244701055991 48.33244701055991
3 49.276914836636315 49.276914836636315 49.276914836636315
5 49.09245604083947 49.09245604083947 49.09245604083947
7 50.10763371419109 50.10763371419109 50.10763371419109
9 51.082862523540484 51.082862523540484 51.082862523540484
11 63.411458333333336 63.411458333333336 63.411458333333336
EOD
$d1_4 << EOD
1 10.597888019448455 10.597888019448455 10.597888019448455
3 30.382967327262985 30.382967327262985 30.382967327262985
5 49.766023823028924 49.766023823028924 49.766023823028924
7 67.8589170392449 67.8589170392449 67.8589170392449
9 83.09792843691149 83.09792843691149 83.09792843691149
11 90.88541666666664 90.88541666666664 90.88541666666664
EOD
$d1_5 << EOD
1 48.33244701055991 48.33244701055991 48.33244701055991
3 49.276914836636315 49.276914836636315 49.276914836636315
5 49.09245604083947 49.09245604083947 49.09245604083947
7 49.95860241761881 49.95860241761881 49.95860241761881
9 50.9180790960452 50.9180790960452 50.9180790960452
11 63.411458333333336 63.411458333333336 63.411458333333336
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/toy_short/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "/work/runs_t1/toy_short/plots/terrain_accuracy_by_boundary_distance.png"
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
