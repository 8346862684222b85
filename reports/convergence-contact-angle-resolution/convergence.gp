# Error against run time (R / h) (fracsph report; rerun with: gnuplot convergence.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'convergence.svg'
set title 'Error against run time (R / h)' noenhanced
set xlabel 'wall time (s)' noenhanced
set ylabel 'relative error of θ (°)' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set logscale x
set logscale y
$d1 << EOD
32.808740854263306 0.0729484660563365
114.61365127563477 0.03265894696127697
222.72875475883484 0.011247266500383697
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'relative error vs finest'
