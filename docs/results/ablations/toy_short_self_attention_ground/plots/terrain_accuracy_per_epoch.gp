# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 85.8150219933528 85.44736693724101 86.18267704946459
2 86.9243958709054 86.1387155317928 87.710076210018
3 87.51826397382501 85.84163324864734 89.19489469900269
4 89.68535431849955 89.09382676194583 90.27688187505326
5 88.45016244833248 86.21254846921603 90.68777642744892
6 91.54333189136231 90.83759921834421 92.24906456438042
7 91.37663999604105 90.77132965966061 91.98195033242149
8 91.77843556749741 91.48654676973429 92.07032436526053
9 92.20618622219915 91.97675526220473 92.43561718219357
10 92.10298158357286 91.47372991295211 92.7322332541936
11 92.62382363839868 92.25902780247034 92.98861947432701
12 92.81810578985727 92.38765182714769 93.24855975256685
13 92.87984111692897 92.74785002035527 93.01183221350267
14 93.24226895974414 92.77881385800737 93.70572406148091
15 93.34991668741135 93.25707973707281 93.44275363774989
EOD
$d1_0 << EOD
1 83.36509961438063 81.45177291150878 85.27842631725247
2 82.72721364061131 81.25084204728257 84.20358523394005
3 83.54229986021714 81.87412675841792 85.21047296201637
4 84.40407797779353 83.9645722754353 84.84358368015177
5 82.3566231262215 79.50834091871606 85.20490533372696
6 86.25885814189762 85.60577063797697 86.91194564581826
7 86.26144402984026 85.54173303031132 86.9811550293692
8 87.53437673609373 86.95089490516234 88.11785856702512
9 87.31616111669491 87.14968470136463 87.4826375320252
10 86.72497022642477 86.5496775274741 86.90026292537544
11 87.49938065574845 86.56958586549555 88.42917544600135
12 87.0518506591042 85.98660395889178 88.11709735931663
13 87.48966237459308 86.80948972375005 88.16983502543611
14 87.6539305329881 87.03628474150366 88.27157632447253
15 87.23204848320027 86.25636376369928 88.20773320270126
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_short_self_attention_ground/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_toy_short_self_attention_ground/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
unset multiplot
unset output
