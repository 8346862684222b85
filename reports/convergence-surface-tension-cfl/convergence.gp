# Error against run time (cfl) (fracsph report; rerun with: gnuplot convergence.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'convergence.svg'
set title 'Error against run time (cfl)' noenhanced
set xlabel 'wall time (s)' noenhanced
set ylabel 'relative error of σ' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set logscale x
set logscale y
$d1 << EOD
331.93870878219604 6.673139945114358e-05
113.80046224594116 4.555440097672965e-06
1268.3022990226746 5.51805514777891e-06
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'relative error vs finest'
