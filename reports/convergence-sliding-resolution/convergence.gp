# Error against run time (R / h) (fracsph report; rerun with: gnuplot convergence.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'convergence.svg'
set title 'Error against run time (R / h)' noenhanced
set xlabel 'wall time (s)' noenhanced
set ylabel 'relative error of ca_over_bo_sin_alpha' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set logscale x
set logscale y
$d1 << EOD
51.38946199417114 0.3890534898305882
182.80404806137085 0.3047225186039157
1141.243103981018 0.18560081022648267
4088.827852487564 0.09881205421539235
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'relative error vs finest'
