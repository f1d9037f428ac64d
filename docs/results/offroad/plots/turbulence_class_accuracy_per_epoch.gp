# made by tcva: gnuplot turbulence_class_accuracy_per_epoch.gp
$d0_0 << EOD
1 75.82614263056037 75.82614263056037 75.82614263056037
2 77.7730890677066 77.7730890677066 77.7730890677066
3 78.29911383379654 78.29911383379654 78.29911383379654
4 78.43371214877115 78.43371214877115 78.43371214877115
5 78.50355776086609 78.50355776086609 78.50355776086609
6 78.59523012674067 78.59523012674067 78.59523012674067
7 78.70363633717969 78.70363633717969 78.70363633717969
8 78.88188815971363 78.88188815971363 78.88188815971363
EOD
$d0_1 << EOD
1 79.5919852160121 79.5919852160121 79.5919852160121
2 80.86084716907004 80.86084716907004 80.86084716907004
3 80.96343291183446 80.96343291183446 80.96343291183446
4 81.09366587605315 81.09366587605315 81.09366587605315
5 81.22171616489385 81.22171616489385 81.22171616489385
6 81.39633019513118 81.39633019513118 81.39633019513118
7 81.56003084847868 81.56003084847868 81.56003084847868
8 81.59859144682275 81.59859144682275 81.59859144682275
EOD
$d0_2 << EOD
1 77.51698849002517 77.51698849002517 77.51698849002517
2 79.51413646086462 79.51413646086462 79.51413646086462
3 79.51559157778327 79.51559157778327 79.51559157778327
4 79.80297716921555 79.80297716921555 79.80297716921555
5 79.9324825749749 79.9324825749749 79.9324825749749
6 79.81971101377997 79.81971101377997 79.81971101377997
7 79.99214236863932 79.99214236863932 79.99214236863932
8 80.14492964509698 80.14492964509698 80.14492964509698
EOD
$d1_0 << EOD
1 72.39043888586811 72.39043888586811 72.39043888586811
2 74.57284175939193 74.57284175939193 74.57284175939193
3 74.68115284983534 74.68115284983534 74.68115284983534
4 75.2361196349202 75.2361196349202 75.2361196349202
5 76.16470866065976 76.16470866065976 76.16470866065976
6 76.61573761601896 76.61573761601896 76.61573761601896
7 76.66763364320315 76.66763364320315 76.66763364320315
8 76.64678776711511 76.64678776711511 76.64678776711511
EOD
$d1_1 << EOD
1 68.83454059625038 68.83454059625038 68.83454059625038
2 76.74125019861893 76.74125019861893 76.74125019861893
3 76.12636974170064 76.12636974170064 76.12636974170064
4 78.96024268681477 78.96024268681477 78.96024268681477
5 78.02596842214211 78.02596842214211 78.02596842214211
6 79.12044980444236 79.12044980444236 79.12044980444236
7 79.16928454912411 79.16928454912411 79.16928454912411
8 77.99127388711447 77.99127388711447 77.99127388711447
EOD
$d1_2 << EOD
1 76.67011182427656 76.67011182427656 76.67011182427656
2 78.08981802862154 78.08981802862154 78.08981802862154
3 77.85541125414913 77.85541125414913 77.85541125414913
4 77.92640385313425 77.92640385313425 77.92640385313425
5 78.46198251570365 78.46198251570365 78.46198251570365
6 78.54886462862999 78.54886462862999 78.54886462862999
7 78.70222030446641 78.70222030446641 78.70222030446641
8 78.46839663142305 78.46839663142305 78.46839663142305
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/offroad/plots/turbulence_class_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "turbulence_class accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d0_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention"
set title "turbulence_class accuracy per epoch (test)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d1_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/offroad/plots/turbulence_class_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "turbulence_class accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d0_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention"
set title "turbulence_class accuracy per epoch (test)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:3:4 with filledcurves fc rgb '#d62728' fs transparent solid 0.18 noborder notitle, \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#d62728' title "self-attention", \
  $d1_2 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder notitle, \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#2ca02c' title "trajectory attention"
unset multiplot
unset output
