# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 85.47946421999039 85.11045206169922 85.84847637828156
2 87.15334167654522 86.95019857831907 87.35648477477137
3 89.07920191715282 88.02347964988775 90.13492418441788
4 90.20770179743863 89.7403751649408 90.67502842993646
5 90.88652840739223 90.44969099593067 91.3233658188538
6 91.34939573072806 90.54815879175207 92.15063266970405
7 91.61446650256327 91.22410216066015 92.0048308444664
8 92.06344167014988 91.49030481947813 92.63657852082164
9 90.7996015832922 88.13287818468967 93.46632498189473
10 91.64352079221153 90.55857689383895 92.72846469058412
11 92.54009011542888 92.09775389095869 92.98242633989908
12 92.71724601107445 92.31234901067413 93.12214301147478
13 92.46923053573283 92.2274356802164 92.71102539124927
14 92.35820325164536 91.5712678603646 93.14513864292613
15 93.13616376896611 92.65209869152896 93.62022884640326
EOD
$d1_0 << EOD
1 82.74015503781426 79.99931716388909 85.48099291173943
2 83.49719041425965 83.23443097833169 83.75994985018761
3 84.46496736366977 84.15550259859116 84.77443212874839
4 85.36165749735676 85.04644912778743 85.6768658669261
5 86.86595139693134 86.00369230563234 87.72821048823033
6 86.93019630821833 85.55448571427722 88.30590690215944
7 87.43826961237039 86.49546528470967 88.38107394003111
8 87.62013998565345 86.59615556509219 88.64412440621471
9 86.2313857846712 82.23732263203581 90.2254489373066
10 88.21166078893266 87.71163840196485 88.71168317590048
11 88.55831902385762 87.52690863287373 89.58972941484151
12 88.90185084060381 87.7938567926041 90.00984488860352
13 88.42431028069238 86.90120568034622 89.94741488103854
14 88.82648441982639 87.48573189949195 90.16723694016082
15 88.90285893092793 87.30949038549706 90.49622747635881
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_self_attention_ground/plots/terrain_accuracy_per_epoch.svg"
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
set output "/work/runs_t1/ablation_toy_short_self_attention_ground/plots/terrain_accuracy_per_epoch.png"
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
