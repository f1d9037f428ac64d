# made by tcva: gnuplot terrain_calibration.gp
$d0_0 << EOD
0.005283288283671378 0.005344506517690875 0.005344506517690875 0.005344506517690875
0.14613740018487997 0.1835985312117503 0.1835985312117503 0.1835985312117503
0.25129724624364275 0.32608695652173914 0.32608695652173914 0.32608695652173914
0.350548329869021 0.4349355216881594 0.4349355216881594 0.4349355216881594
0.44677232244853365 0.45203488372093026 0.45203488372093026 0.45203488372093026
0.5459006677342677 0.5628415300546448 0.5628415300546448 0.5628415300546448
0.6530752312391996 0.63125 0.63125 0.63125
0.7521995919393992 0.6946688206785138 0.6946688206785138 0.6946688206785138
0.8562964729868165 0.8265204386839482 0.8265204386839482 0.8265204386839482
0.9905979824715434 0.9887059320244881 0.9887059320244881 0.9887059320244881
EOD
$d0_1 << EOD
0 0 0 0
1 1 1 1
EOD
$d1_0 << EOD
0.025513800893760336 0.09476860751121308 0.09476860751121308 0.09476860751121308
0.14772153173853464 0.14085016036499978 0.14085016036499978 0.14085016036499978
0.2548885712162529 0.39129248518864984 0.39129248518864984 0.39129248518864984
0.34911224625049264 0.623669710921579 0.623669710921579 0.623669710921579
0.4490054036248767 0.557241924691283 0.557241924691283 0.557241924691283
0.5458636392225968 0.5673124500437712 0.5673124500437712 0.5673124500437712
0.648050570181563 0.8635862913096696 0.8635862913096696 0.8635862913096696
0.7514522804433598 0.9444015444015444 0.9444015444015444 0.9444015444015444
0.8543251168309242 0.9558062600729493 0.9558062600729493 0.9558062600729493
0.9759401399521996 0.9631970948975432 0.9631970948975432 0.9631970948975432
EOD
$d1_1 << EOD
0 0 0 0
1 1 1 1
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_no_attention_ground/plots/terrain_calibration.svg"
set multiplot layout 1,2
set title "terrain calibration (validation)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
set title "terrain calibration (test)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_no_attention_ground/plots/terrain_calibration.png"
set multiplot layout 1,2
set title "terrain calibration (validation)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
set title "terrain calibration (test)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
unset multiplot
unset output
