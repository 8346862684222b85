# Error against run time (cfl) (fracsph report; rerun with: gnuplot convergence.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set output 'convergence.svg'
set title 'Error against run time (cfl)' noenhanced
set xlabel 'wall seconds' noenhanced
set ylabel 'relative error of surface_tension' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set logscale x
set logscale y
$d1 << EOD
78.09870266914368 0.0011470897843801036
156.02133774757385 0.010711592795774117
304.7431073188782 0.008521789207475348
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc 1 title 'relative error vs finest'
