# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 82.06430064323514 81.78612246648959 82.3424788199807
2 83.86432588790177 83.47283419859919 84.25581757720435
3 83.66687633481205 81.75162174336224 85.58213092626185
4 84.42285718552807 83.06573454276513 85.77997982829102
5 84.9115581176821 84.15323278492765 85.66988345043656
6 85.54216422267926 85.10919811698972 85.9751303283688
7 85.73824401653064 85.30796222793177 86.16852580512952
8 86.13967529302545 85.84241322089065 86.43693736516025
9 85.02891921233169 83.87540445546657 86.18243396919681
10 86.3412914915811 85.95521726953591 86.7273657136263
11 86.58478468176774 85.8834219177075 87.286147445828
12 86.3308401321451 85.2491197905354 87.4125604737548
13 86.81480736918752 86.25180067483501 87.37781406354003
14 87.1776577323795 86.6282542721124 87.7270611926466
15 87.2027386776487 86.9504953148907 87.45498204040669
EOD
$d1_0 << EOD
1 79.9032280534472 78.18840523481215 81.61805087208224
2 80.8449579202963 78.4334534156933 83.2564624248993
3 78.64375085971567 75.97099393829309 81.31650778113824
4 82.37359008756488 81.61023153071262 83.13694864441713
5 81.40855581425457 79.35738657406485 83.45972505444429
6 83.04791219164849 82.13354195460026 83.96228242869672
7 81.84323112849773 79.84232806991415 83.84413418708132
8 81.71761982100469 80.53756188748709 82.89767775452229
9 83.09308140901041 82.66052048820518 83.52564232981564
10 82.02206568380917 81.33878075680677 82.70535061081158
11 82.40966238982925 81.16176014216558 83.65756463749292
12 83.21507955595199 81.9537821235703 84.47637698833367
13 83.16363817065434 82.08528071431527 84.2419956269934
14 82.98930623974597 82.63958267211574 83.3390298073762
15 83.13555349618301 82.56175895608843 83.70934803627759
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_short_no_attention_ground/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_toy_short_no_attention_ground/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
unset multiplot
unset output
