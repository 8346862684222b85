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
54.06899404525757 0.2192949190183743
358.28503346443176 0.31845354970656026
813.4783847332001 0.2649022000103316
4652.098858118057 0.28563152566417194
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'relative error vs finest'
