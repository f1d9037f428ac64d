# made by tcva: gnuplot terrain_calibration.gp
$d0_0 << EOD
0.015868742892688737 0.013730414369165255 0.013730414369165255 0.013730414369165255
0.14476755104189823 0.1166497975708502 0.1166497975708502 0.1166497975708502
0.24640438492946953 0.20345572354211663 0.20345572354211663 0.20345572354211663
0.3477684197347874 0.2862880091795754 0.2862880091795754 0.2862880091795754
0.4484407879294722 0.3618917066483893 0.3618917066483893 0.3618917066483893
0.5508348976583224 0.4865061998541211 0.4865061998541211 0.4865061998541211
0.6516062067618783 0.5768512756689483 0.5768512756689483 0.5768512756689483
0.7528537820786793 0.6887883358471594 0.6887883358471594 0.6887883358471594
0.8564647825037336 0.8164225941422594 0.8164225941422594 0.8164225941422594
0.9805626180635166 0.9739313372766633 0.9739313372766633 0.9739313372766633
EOD
$d0_1 << EOD
0 0 0 0
1 1 1 1
EOD
$d1_0 << EOD
0.019324845823750773 0.058445120093176324 0.058445120093176324 0.058445120093176324
0.14506431175443624 0.2382363346895454 0.2382363346895454 0.2382363346895454
0.24728515799183007 0.3258458913847029 0.3258458913847029 0.3258458913847029
0.3486351536554449 0.3955764705882353 0.3955764705882353 0.3955764705882353
0.44963285850136275 0.4921179624664879 0.4921179624664879 0.4921179624664879
0.5499341351602215 0.5643989431968296 0.5643989431968296 0.5643989431968296
0.6513714605443852 0.660712513644934 0.660712513644934 0.660712513644934
0.7534061488246013 0.7424050160483691 0.7424050160483691 0.7424050160483691
0.8563833641533956 0.8291077002009491 0.8291077002009491 0.8291077002009491
0.9786670487822943 0.9715646642946526 0.9715646642946526 0.9715646642946526
EOD
$d1_1 << EOD
0 0 0 0
1 1 1 1
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_self_attention_ground/plots/terrain_calibration.svg"
set multiplot layout 1,2
set title "terrain calibration (validation)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
set title "terrain calibration (test)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_self_attention_ground/plots/terrain_calibration.png"
set multiplot layout 1,2
set title "terrain calibration (validation)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
set title "terrain calibration (test)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
unset multiplot
unset output
