# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 96.86345118327476 96.66488757058326 97.06201479596626
2 96.87003431391598 96.81394610099503 96.92612252683693
3 96.91489918826362 96.79620065643928 97.03359772008795
4 97.0696415107529 96.95578585983421 97.1834971616716
5 97.1063172975538 97.0435511705423 97.1690834245653
6 96.84308610804256 96.58968697824476 97.09648523784035
7 97.03362223401354 96.9644362365884 97.10280823143867
8 97.15150237243472 97.00635382763627 97.29665091723317
9 97.16997138353348 97.02426399297113 97.31567877409583
10 97.04378023421508 96.82939645106521 97.25816401736495
11 97.02354572462146 96.69660217222513 97.35048927701779
12 97.0828718517401 96.87834096957147 97.28740273390872
13 97.12030591422212 97.02213015700991 97.21848167143432
14 97.04460425239758 96.81599381269642 97.27321469209873
15 97.21203161159349 97.10878001222018 97.3152832109668
EOD
$d1_0 << EOD
1 82.07303758565565 74.33826333775094 89.80781183356036
2 80.52367004476683 74.84321757816623 86.20412251136743
3 81.85887219661909 74.00360876917554 89.71413562406264
4 83.28214885195197 81.8104196895197 84.75387801438424
5 80.38553237938793 74.02472439880222 86.74634035997363
6 77.53164720923118 70.39254625057339 84.67074816788897
7 84.81281871613116 79.8970696556296 89.72856777663273
8 81.64858060571616 78.08694893179073 85.2102122796416
9 82.62424183547961 80.9429331152334 84.30555055572582
10 77.86601694676943 73.48685482774567 82.2451790657932
11 78.14635739314527 74.06865518207361 82.22405960421692
12 84.09262541472563 78.6764727208758 89.50877810857547
13 77.86178532217987 74.49691574134427 81.22665490301547
14 79.76414277411305 73.28481021542851 86.2434753327976
15 80.8599889607258 73.96780729202837 87.75217062942323
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_no_attention_ground/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "/work/runs_t1/ablation_toy_swap_no_attention_ground/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "no-attention"
unset multiplot
unset output
