# made by tcva: gnuplot terrain_calibration.gp
$d0_0 << EOD
0.004924763783844432 0.003536447629098854 0.003536447629098854 0.003536447629098854
0.1431004850375921 0.09273182957393483 0.09273182957393483 0.09273182957393483
0.24833560524182494 0.20950323974082075 0.20950323974082075 0.20950323974082075
0.3467472926236256 0.296398891966759 0.296398891966759 0.296398891966759
0.4493095953975405 0.3742857142857143 0.3742857142857143 0.3742857142857143
0.552004683673667 0.42105263157894735 0.42105263157894735 0.42105263157894735
0.6500333392439075 0.544468546637744 0.544468546637744 0.544468546637744
0.7524546576495558 0.7029096477794793 0.7029096477794793 0.7029096477794793
0.8538643478551743 0.7893231649189705 0.7893231649189705 0.7893231649189705
0.9937369953384525 0.9912163778666393 0.9912163778666393 0.9912163778666393
EOD
$d0_1 << EOD
0 0 0 0
1 1 1 1
EOD
$d1_0 << EOD
0.01776622430887122 0.15100685355088486 0.15100685355088486 0.15100685355088486
0.14690026558752817 0.4417404502909183 0.4417404502909183 0.4417404502909183
0.24951442068135862 0.5374735004364634 0.5374735004364634 0.5374735004364634
0.3494991806157485 0.5851553509781358 0.5851553509781358 0.5851553509781358
0.4501520767124962 0.625601793840269 0.625601793840269 0.625601793840269
0.5506219361790076 0.629894344313238 0.629894344313238 0.629894344313238
0.6512069193589272 0.6559773245150892 0.6559773245150892 0.6559773245150892
0.7520936717667532 0.6465014577259475 0.6465014577259475 0.6465014577259475
0.8527679437027804 0.6636954627705918 0.6636954627705918 0.6636954627705918
0.9831113497118061 0.9300853506667072 0.9300853506667072 0.9300853506667072
EOD
$d1_1 << EOD
0 0 0 0
1 1 1 1
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_self_attention_ground/plots/terrain_calibration.svg"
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
set output "/work/runs_t1/ablation_toy_swap_self_attention_ground/plots/terrain_calibration.png"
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
