# made by tcva: gnuplot terrain_accuracy_by_boundary_distance.gp
$d0_0 << EOD
1 87.21359329892861 86.83577842957324 87.59140816828399
3 82.63157364177538 81.84525831154173 83.41788897200902
5 71.93595798634938 71.00984506550688 72.86207090719188
7 72.73967688491261 71.44216981044012 74.0371839593851
9 82.34945028287747 82.17757909763338 82.52132146812156
11 89.88753352631407 88.95011070363192 90.82495634899622
EOD
$d0_1 << EOD
1 51.50271271372307 51.50271271372307 51.50271271372307
3 49.56020050418832 49.56020050418832 49.56020050418832
5 49.48527700827114 49.48527700827114 49.48527700827114
7 47.517957627329714 47.517957627329714 47.517957627329714
9 47.30333651779231 47.30333651779231 47.30333651779231
11 59.22397145084443 59.22397145084443 59.22397145084443
EOD
$d0_2 << EOD
1 10.465486101548224 10.465486101548224 10.465486101548224
3 30.063504874917566 30.063504874917566 30.063504874917566
5 48.911273766459665 48.911273766459665 48.911273766459665
7 66.67976394089068 66.67976394089068 66.67976394089068
9 81.90473863928334 81.90473863928334 81.90473863928334
11 90.59399156663288 90.59399156663288 90.59399156663288
EOD
$d0_3 << EOD
1 51.50271271372307 51.50271271372307 51.50271271372307
3 49.56020050418832 49.56020050418832 49.56020050418832
5 49.48527700827114 49.48527700827114 49.48527700827114
7 47.517957627329714 47.517957627329714 47.517957627329714
9 47.30333651779231 47.30333651779231 47.30333651779231
11 59.22397145084443 59.22397145084443 59.22397145084443
EOD
$d1_0 << EOD
1 82.271509377791 81.65826594060391 82.8847528149781
3 78.09585152317565 76.60657268153918 79.58513036481213
5 66.78826791186343 66.07754634251711 67.49898948120975
7 71.36704119850187 71.14428935700197 71.58979304000177
9 79.37213250966367 79.23576036929174 79.5085046500356
11 84.8360655737705 84.36064178010426 85.31148936743674
13 86.1111111111111 76.48860662461735 95.73361559760485
EOD
$d1_1 << EOD
1 49.27805894611492 49.27805894611492 49.27805894611492
3 49.309382380304875 49.309382380304875 49.309382380304875
5 48.34379104042025 48.34379104042025 48.34379104042025
7 49.37399678972712 49.37399678972712 49.37399678972712
9 50.796575268234534 50.796575268234534 50.796575268234534
11 61.748633879781416 61.748633879781416 61.748633879781416
13 91.66666666666667 91.66666666666667 91.66666666666667
EOD
$d1_2 << EOD
1 11.09705269425424 11.09705269425424 11.09705269425424
3 28.848493523223357 28.848493523223357 28.848493523223357
5 47.8257697358821 47.8257697358821 47.8257697358821
7 66.3884430176565 66.3884430176565 66.3884430176565
9 81.83591633250244 81.83591633250244 81.83591633250244
11 90.07285974499091 90.07285974499091 90.07285974499091
13 91.66666666666667 91.66666666666667 91.66666666666667
EOD
$d1_3 << EOD
1 49.27805894611492 49.27805894611492 49.27805894611492
3 49.309382380304875 49.309382380304875 49.309382380304875
5 48.34379104042025 48.34379104042025 48.34379104042025
7 49.37399678972712 49.37399678972712 49.37399678972712
9 50.796575268234534 50.796575268234534 50.796575268234534
11 61.748633879781416 61.748633879781416 61.748633879781416
13 91.66666666666667 91.66666666666667 91.66666666666667
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_short_no_attention_ground/plots/terrain_accuracy_by_boundary_distance.svg"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
set title "terrain accuracy by distance to the next boundary (test)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_toy_short_no_attention_ground/plots/terrain_accuracy_by_boundary_distance.png"
set multiplot layout 1,2
set title "terrain accuracy by distance to the next boundary (validation)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d0_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d0_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d0_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
set title "terrain accuracy by distance to the next boundary (test)" noenhanced
set xlabel "distance along the path to the boundary [m]"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention", \
  $d1_1 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#d62728' title "majority class", \
  $d1_2 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#2ca02c' title "constant class (oracle)", \
  $d1_3 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 2 lc rgb '#9467bd' title "scenery only"
unset multiplot
unset output
