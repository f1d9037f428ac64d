# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 88.7669621701862 87.60576982191952 89.92815451845289
3 65.75361227552101 60.88708113713801 70.620143413904
5 66.14773391302442 63.075743508733055 69.2197243173158
7 74.53291123483042 72.20792984768988 76.85789262197096
9 84.7116779198474 83.41211338807803 86.01124245161678
11 89.2886883222642 86.84831493544716 91.72906170908125
EOD
$d0_1 << EOD
1 90.66290819746645 89.43721966281672 91.88859673211618
3 74.62221443835709 69.8290370721886 79.41539180452558
5 73.3647070208546 69.53736395267839 77.1920500890308
7 79.3642266987193 77.17037710993729 81.55807628750132
9 85.57138225344721 82.6962034039661 88.44656110292833
11 89.23331985363991 85.83275559155275 92.63388411572707
EOD
$d0_2 << EOD
1 92.86124318238107 91.69500549391864 94.0274808708435
3 80.26742901655568 77.34279264981446 83.1920653832969
5 66.34120080408105 63.76184974043874 68.92055186772338
7 74.78216596523252 72.481178453867 77.08315347659804
9 84.0224080865796 82.83312542830858 85.21169074485063
11 88.52270252028161 84.79415012576354 92.25125491479969
EOD
$d0_3 << EOD
1 51.240714779124545 51.240714779124545 51.240714779124545
3 50.07094968623674 50.07094968623674 50.07094968623674
5 50.17654179529523 50.17654179529523 50.17654179529523
7 44.10313766107433 44.10313766107433 44.10313766107433
9 46.60596064263577 46.60596064263577 46.60596064263577
11 61.24258382643558 61.24258382643558 61.24258382643558
EOD
$d0_4 << EOD
1 9.95462621070048 9.95462621070048 9.95462621070048
3 27.525133064337723 27.525133064337723 27.525133064337723
5 50.439602817769675 50.439602817769675 50.439602817769675
7 69.26288850874342 69.26288850874342 69.26288850874342
9 82.91047494726187 82.91047494726187 82.91047494726187
11 90.24685503773584 90.24685503773584 90.24685503773584
EOD
$d0_5 << EOD
1 51.240714779124545 51.240714779124545 51.240714779124545
3 50.07094968623674 50.07094968623674 50.07094968623674
5 50.17654179529523 50.17654179529523 50.17654179529523
7 44.10313766107433 44.10313766107433 44.10313766107433
9 46.60596064263577 46.60596064263577 46.60596064263577
11 61.24258382643558 61.24258382643558 61.24258382643558
EOD
$d1_0 << EOD
1 50.59499100594991 46.87894102559716 54.31104098630266
3 31.31724997168422 29.235623139165625 33.398876804202814
5 51.660074313795995 50.624708697506136 52.695439930085854
7 70.55303602922649 69.73845520402524 71.36761685442774
9 76.77002583979329 76.10759916509916 77.43245251448742
11 82.3611111111111 81.00312149315774 83.71910072906446
EOD
$d1_1 << EOD
1 49.88238549882386 47.335264740425686 52.42950625722203
3 30.26390304677766 28.846746611328783 31.681059482226537
5 51.222581805106074 49.68203036053132 52.76313324968083
7 67.89493575207861 66.10612972459775 69.68374177955947
9 74.63393626184325 72.12071026975573 77.14716225393076
11 79.35185185185185 74.64217352325575 84.06153018044795
EOD
$d1_2 << EOD
1 78.91241178912412 74.95974487956113 82.86507869868711
3 53.27896704043493 49.13559873678426 57.422335344085596
5 51.30648447800551 49.13758059449797 53.47538836151305
7 68.36104812295288 67.58895614427051 69.13314010163525
9 79.7071490094746 78.8327605415871 80.5815374773621
11 84.9074074074074 83.73326907524834 86.08154573956647
EOD
$d1_3 << EOD
1 55.45869655458696 55.45869655458696 55.45869655458696
3 54.19639823309547 54.19639823309547 54.19639823309547
5 50.7371449119022 50.7371449119022 50.7371449119022
7 45.200302343159485 45.200302343159485 45.200302343159485
9 46.09819121447028 46.09819121447028 46.09819121447028
11 57.49999999999999 57.49999999999999 57.49999999999999
EOD
$d1_4 << EOD
1 8.67579908675799 8.67579908675799 8.67579908675799
3 29.79952429493714 29.79952429493714 29.79952429493714
5 48.651564185544764 48.651564185544764 48.651564185544764
7 68.44293272864701 68.44293272864701 68.44293272864701
9 83.66925064599484 83.66925064599484 83.66925064599484
11 90.83333333333333 90.83333333333333 90.83333333333333
EOD
$d1_5 << EOD
1 55.45869655458696 55.45869655458696 55.45869655458696
3 54.19639823309547 54.19639823309547 54.19639823309547
5 50.7371449119022 50.7371449119022 50.7371449119022
7 45.200302343159485 45.200302343159485 45.200302343159485
9 46.09819121447028 46.09819121447028 46.09819121447028
11 57.49999999999999 57.49999999999999 57.49999999999999
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/toy_swap/plots/terrain_accuracy_by_boundary_distance.svg"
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
set output "/work/runs_t1/toy_swap/plots/terrain_accuracy_by_boundary_distance.png"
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
