# made by tcva: gnuplot terrain_calibration.gp
$d0_0 << EOD
0.005738223252517123 0.006089643947844851 0.006089643947844851 0.006089643947844851
0.14314710418152254 0.23982558139534885 0.23982558139534885 0.23982558139534885
0.24954492937764403 0.35036496350364965 0.35036496350364965 0.35036496350364965
0.3516160658080098 0.43440233236151604 0.43440233236151604 0.43440233236151604
0.45195043796903633 0.550561797752809 0.550561797752809 0.550561797752809
0.551734078131365 0.6161048689138576 0.6161048689138576 0.6161048689138576
0.6519170480419652 0.6951788491446346 0.6951788491446346 0.6951788491446346
0.7546896404840729 0.7784090909090909 0.7784090909090909 0.7784090909090909
0.8570902592584856 0.8993610223642172 0.8993610223642172 0.8993610223642172
0.989154149463837 0.9931908039244399 0.9931908039244399 0.9931908039244399
EOD
$d0_1 << EOD
0 0 0 0
1 1 1 1
EOD
$d1_0 << EOD
0.01859632021413389 0.08727257232945587 0.08727257232945587 0.08727257232945587
0.14644837500983057 0.2673164153487802 0.2673164153487802 0.2673164153487802
0.2500066077550267 0.5292435825719436 0.5292435825719436 0.5292435825719436
0.3508622006027041 0.5963949354456434 0.5963949354456434 0.5963949354456434
0.45054225938269266 0.6715927750410509 0.6715927750410509 0.6715927750410509
0.551039381011455 0.7239303163401273 0.7239303163401273 0.7239303163401273
0.6502692573731951 0.7560053483332565 0.7560053483332565 0.7560053483332565
0.7521247359110219 0.7911180455133572 0.7911180455133572 0.7911180455133572
0.8536929724921781 0.8142587061950297 0.8142587061950297 0.8142587061950297
0.9762878041790355 0.9314854163962204 0.9314854163962204 0.9314854163962204
EOD
$d1_1 << EOD
0 0 0 0
1 1 1 1
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_paper_trajectory/plots/terrain_calibration.svg"
set multiplot layout 1,2
set title "terrain calibration (validation)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
set title "terrain calibration (test)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_paper_trajectory/plots/terrain_calibration.png"
set multiplot layout 1,2
set title "terrain calibration (validation)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
set title "terrain calibration (test)" noenhanced
set xlabel "predicted probability"
set ylabel "observed rate"
set yrange [0:1]
set key top left box opaque noenhanced
set grid
plot $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "trajectory attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "perfectly calibrated"
unset multiplot
unset output
