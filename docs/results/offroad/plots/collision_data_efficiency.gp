# made by tcva: gnuplot collision_data_efficiency.gp
$d0_0 << EOD
10 99.77518443606944 99.77518443606944 99.77518443606944
25 99.77518443606944 99.77518443606944 99.77518443606944
100 99.77518443606944 99.77518443606944 99.77518443606944
EOD
$d0_1 << EOD
10 99.77518443606944 99.77518443606944 99.77518443606944
25 99.77518443606944 99.77518443606944 99.77518443606944
100 99.77882222836605 99.77882222836605 99.77882222836605
EOD
$d0_2 << EOD
10 99.77518443606944 99.77518443606944 99.77518443606944
25 99.77518443606944 99.77518443606944 99.77518443606944
100 99.77518443606944 99.77518443606944 99.77518443606944
EOD
$d1_0 << EOD
10 99.71632115477406 99.71632115477406 99.71632115477406
25 99.71632115477406 99.71632115477406 99.71632115477406
100 99.71632115477406 99.71632115477406 99.71632115477406
EOD
$d1_1 << EOD
10 99.71632115477406 99.71632115477406 99.71632115477406
25 99.71632115477406 99.71632115477406 99.71632115477406
100 99.69503795261426 99.69503795261426 99.69503795261426
EOD
$d1_2 << EOD
10 99.71632115477406 99.71632115477406 99.71632115477406
25 99.71632115477406 99.71632115477406 99.71632115477406
100 99.71209366941356 99.71209366941356 99.71209366941356
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/offroad/plots/collision_data_efficiency.svg"
set multiplot layout 1,2
set title "collision (validation)" noenhanced
set xlabel "training set [% of the train split]"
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
set title "collision (test)" noenhanced
set xlabel "training set [% of the train split]"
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
set output "runs/offroad/plots/collision_data_efficiency.png"
set multiplot layout 1,2
set title "collision (validation)" noenhanced
set xlabel "training set [% of the train split]"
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
set title "collision (test)" noenhanced
set xlabel "training set [% of the train split]"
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
