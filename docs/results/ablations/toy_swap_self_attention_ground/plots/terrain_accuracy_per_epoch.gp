# made by tcva: gnuplot terrain_accuracy_per_epoch.gp
$d0_0 << EOD
1 96.25915082164737 95.82336698510917 96.69493465818556
2 96.5566475020948 96.05138537410967 97.06190963007994
3 96.69561446395807 96.2866646635296 97.10456426438652
4 96.97270980436713 96.60745585497804 97.33796375375621
5 96.73240026630822 96.40770548834553 97.05709504427091
6 96.91939073387125 96.46588565577315 97.37289581196936
7 97.19059849864702 96.82307085190428 97.55812614538976
8 97.3525270891276 96.72039337043033 97.98466080782488
9 97.32660854831687 96.90618991338869 97.74702718324505
10 97.51779514005068 97.3398327562627 97.69575752383867
11 97.67848486436701 97.42292690628291 97.9340428224511
12 97.5592674871164 97.11027354443715 98.00826142979565
13 97.68469684301859 97.28536096143614 98.08403272460103
14 97.5201998624389 97.31992729794133 97.72047242693647
15 97.74288878844659 97.44151226882269 98.04426530807049
EOD
$d1_0 << EOD
1 74.22041994176864 66.01791875744347 82.42292112609381
2 70.87870798825405 69.23025580354049 72.52716017296761
3 70.72202072882173 63.637768520320705 77.80627293732276
4 66.9383236364943 62.34884334773594 71.52780392525267
5 68.46323304459439 61.79993668503211 75.12652940415667
6 69.44023791393786 68.47764011549656 70.40283571237917
7 68.28397573613007 64.02523806278694 72.54271340947321
8 65.4180237073761 61.53811054500559 69.2979368697466
9 68.95883176544932 66.40882494495688 71.50883858594176
10 70.95990468096586 65.37446885581748 76.54534050611424
11 72.81387332677373 69.900456699267 75.72728995428047
12 66.92335298168719 65.40921844770118 68.4374875156732
13 72.27469266513769 63.49583720291988 81.05354812735551
14 72.69430943558636 64.50474452898801 80.88387434218471
15 71.10690186146529 62.5720778773211 79.64172584560947
EOD
set terminal svg size 900,380 dynamic font 'DejaVu Sans,11' background rgb 'white'
set output "runs/ablation_toy_swap_self_attention_ground/plots/terrain_accuracy_per_epoch.svg"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
unset multiplot
set terminal pngcairo size 900,380 font 'DejaVu Sans,10' background rgb 'white'
set output "runs/ablation_toy_swap_self_attention_ground/plots/terrain_accuracy_per_epoch.png"
set multiplot layout 1,2
set title "terrain accuracy per epoch (validation)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d0_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d0_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
set title "terrain accuracy per epoch (test, 2000 samples)" noenhanced
set xlabel "epoch"
set ylabel "accuracy [%]"
set xtics 2
set yrange [0:100]
set key bottom left box opaque noenhanced
set grid
plot $d1_0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 noborder notitle, \
  $d1_0 using 1:2 with linespoints lw 2 pt 7 ps 0.5 dt 1 lc rgb '#1f77b4' title "self-attention"
unset multiplot
unset output
