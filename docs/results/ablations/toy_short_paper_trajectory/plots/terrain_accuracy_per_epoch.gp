# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 52.13725517718718 48.998397179435756 55.2761131749386
2 53.54084247318925 52.73375196793105 54.34793297844745
3 53.83695570069951 53.44323675990028 54.230674641498744
4 54.60165606626882 53.396956747518594 55.80635538501905
5 69.19593200285662 54.10446217312627 84.28740183258698
6 75.07901570043298 56.305727151566856 93.8523042492991
7 75.23049997288689 56.333810941113924 94.12718900465985
8 75.15036570018391 56.40499881393178 93.89573258643604
9 75.73932476216727 56.443524989155684 95.03512453517885
10 75.58322881363745 56.4191416667357 94.7473159605392
11 75.66504325502957 56.37484539826987 94.95524111178928
12 75.96702390096557 56.48832238846549 95.44572541346565
13 76.23451136257717 56.40232363796297 96.06669908719135
14 76.64280131722768 56.52178150392663 96.76382113052873
15 76.67665784255793 56.54718733579123 96.80612834932464
EOD
$d1_0 << EOD
1 46.84769925028227 42.856071586220104 50.83932691434443
2 45.197445366347836 43.999089634132964 46.39580109856271
3 45.0561028816794 44.02306603990948 46.08913972344932
4 44.74597531692337 44.074496324385464 45.41745430946128
5 63.76397741122224 45.548716766479075 81.97923805596541
6 69.82573089614745 47.35405382679775 92.29740796549714
7 70.20761039428722 47.42613138410026 92.98908940447417
8 70.28752950726773 47.46922068669281 93.10583832784266
9 70.517360799413 47.47461362803211 93.5601079707939
10 70.73207470798644 47.536490950237244 93.92765846573565
11 70.46647841710364 47.40519791130596 93.52775892290133
12 70.81760027297393 47.508838647847 94.12636189810087
13 71.54404450698509 47.47660335571244 95.61148565825773
14 71.64481098517939 47.553490596453116 95.73613137390566
15 71.54846876956283 47.54457397900244 95.55236356012321
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_short_paper_trajectory/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_toy_short_paper_trajectory/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention"
unset multiplot
unset output
