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
91.69167065620422 0.19008324700311086
389.0547592639923 0.14870214584844943
740.4673368930817 0.05231920894637817
326.66121554374695 0.022488365672196538
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'relative error vs finest'
