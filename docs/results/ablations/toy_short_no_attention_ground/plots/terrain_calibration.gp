# made by tcva: gnuplot terrain_calibration.gp
$d0_0 << EOD
0.023002401054149496 0.019147458579979498 0.019147458579979498 0.019147458579979498
0.14576892920157444 0.15490282040040917 0.15490282040040917 0.15490282040040917
0.24632840127348768 0.27730169193583826 0.27730169193583826 0.27730169193583826
0.34843358873303387 0.38159974707556116 0.38159974707556116 0.38159974707556116
0.4488124541353652 0.4796780684104628 0.4796780684104628 0.4796780684104628
0.5500633316144111 0.5408730158730158 0.5408730158730158 0.5408730158730158
0.6527782294133031 0.6067375886524823 0.6067375886524823 0.6067375886524823
0.7519700593602603 0.720565942395149 0.720565942395149 0.720565942395149
0.8542213393506902 0.8159255429162358 0.8159255429162358 0.8159255429162358
0.9715764935977145 0.9691833590138675 0.9691833590138675 0.9691833590138675
EOD
$d0_1 << EOD
0 0 0 0
1 1 1 1
EOD
$d1_0 << EOD
0.027584739683911938 0.04718109566465538 0.04718109566465538 0.04718109566465538
0.14779017503154884 0.2582880172247219 0.2582880172247219 0.2582880172247219
0.24747072616609303 0.3726935902185995 0.3726935902185995 0.3726935902185995
0.3483302679118795 0.4612687893195025 0.4612687893195025 0.4612687893195025
0.4492620176082017 0.5353025523372527 0.5353025523372527 0.5353025523372527
0.5500159751645697 0.6187744140625 0.6187744140625 0.6187744140625
0.6518892113174543 0.6916607888882861 0.6916607888882861 0.6916607888882861
0.7519780369087998 0.7685510851848675 0.7685510851848675 0.7685510851848675
0.8539907552409676 0.8426486954371213 0.8426486954371213 0.8426486954371213
0.9703751800857776 0.9721071012805588 0.9721071012805588 0.9721071012805588
EOD
$d1_1 << EOD
0 0 0 0
1 1 1 1
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_short_no_attention_ground/plots/terrain_calibration.svg"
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
set output "/work/runs_t1/ablation_toy_short_no_attention_ground/plots/terrain_calibration.png"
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
