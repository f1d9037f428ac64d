# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 83.7319910822601 82.87000188424463 84.59398028027556
2 84.97918019115825 84.77310036021207 85.18526002210443
3 85.5348731579295 84.61567975837463 86.45406655748437
4 86.14980497155773 85.99656892863695 86.30304101447851
5 86.53521680698945 85.58608769475723 87.48434591922168
6 86.62720688319628 85.97538684548259 87.27902692090997
7 86.65858864717688 86.20234979326908 87.11482750108469
8 87.05872044460119 86.81895491788391 87.29848597131847
9 87.21741596446589 87.06151051416072 87.37332141477106
10 86.89448391699587 86.71226064889365 87.07670718509809
11 87.54644574936471 87.11713866003835 87.97575283869106
12 87.77887660676849 87.37838742768392 88.17936578585307
13 87.10159151363223 86.29468834391007 87.90849468335439
14 88.01196711016966 87.57407777721276 88.44985644312656
15 87.87804490011793 87.60209458976495 88.15399521047091
EOD
$d1_0 << EOD
1 81.85263707901962 80.69778049259966 83.00749366543957
2 81.21022714613152 80.21819022745407 82.20226406480896
3 82.37234780857726 81.49115467885501 83.25354093829951
4 80.65201177665752 78.8579108364074 82.44611271690763
5 81.92552623281624 80.68014800201257 83.1709044636199
6 82.41801405590289 82.2571264868856 82.57890162492018
7 82.24018503722901 80.885132705024 83.59523736943402
8 82.30006104231491 80.79391816663481 83.806203917995
9 82.62247674132936 82.39270327326597 82.85225020939276
10 83.06101923282067 81.81061811826366 84.31142034737768
11 82.19009737318696 80.171835166787 84.20835957958691
12 82.48711097303412 81.87937639078015 83.09484555528809
13 82.53640363934905 81.82406055723915 83.24874672145894
14 83.58432428228382 82.52052994108338 84.64811862348425
15 83.45636058301085 82.74924952900155 84.16347163702015
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_no_attention_ground/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_no_attention_ground/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
unset multiplot
unset output
