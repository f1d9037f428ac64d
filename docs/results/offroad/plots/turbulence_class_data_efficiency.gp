# made by tcva: gnuplot turbulence_class_data_efficiency.gp
$d0_0 << EOD
10 74.37684617959053 74.37684617959053 74.37684617959053
25 77.8356590952083 77.8356590952083 77.8356590952083
100 78.88188815971363 78.88188815971363 78.88188815971363
EOD
$d0_1 << EOD
10 79.34679801522051 79.34679801522051 79.34679801522051
25 80.52689783624115 80.52689783624115 80.52689783624115
100 81.59859144682275 81.59859144682275 81.59859144682275
EOD
$d0_2 << EOD
10 77.55336641299128 77.55336641299128 77.55336641299128
25 79.40645780888495 79.40645780888495 79.40645780888495
100 80.14492964509698 80.14492964509698 80.14492964509698
EOD
$d1_0 << EOD
10 68.26397584793881 68.26397584793881 68.26397584793881
25 73.50197598496764 73.50197598496764 73.50197598496764
100 76.64678776711511 76.64678776711511 76.64678776711511
EOD
$d1_1 << EOD
10 69.55467086110961 69.55467086110961 69.55467086110961
25 75.2200843456217 75.2200843456217 75.2200843456217
100 77.99127388711447 77.99127388711447 77.99127388711447
EOD
$d1_2 << EOD
10 75.23349567848953 75.23349567848953 75.23349567848953
25 76.53162523488054 76.53162523488054 76.53162523488054
100 78.46839663142305 78.46839663142305 78.46839663142305
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/offroad/plots/turbulence_class_data_efficiency.svg"
set multiplot layout 1,2
set title "turbulence_class (validation)" noenhanced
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
set title "turbulence_class (test)" noenhanced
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
set output "runs/offroad/plots/turbulence_class_data_efficiency.png"
set multiplot layout 1,2
set title "turbulence_class (validation)" noenhanced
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
set title "turbulence_class (test)" noenhanced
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
