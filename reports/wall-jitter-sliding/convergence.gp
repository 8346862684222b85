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
28.401305437088013 0.44206833395514433
93.30617022514343 0.38654057271458314
189.23937344551086 0.28110686774329824
360.01360630989075 0.16684720739221381
EOD
$d2 << EOD
24.238781690597534 0.3253502325372468
79.86132049560547 0.20687580524865065
135.10354804992676 0.14002540007974146
314.089209318161 0.11200891419876396
EOD
$d3 << EOD
18.89793825149536 0.19127728585585785
68.94002342224121 0.11960424024704866
125.728182554245 0.09844798549791042
286.13377571105957 0.09240740732818876
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'wall.jitter = 0', \
     $d2 using 1:2 with points pt 7 ps 1.2 lc rgb '#d55e00' title 'wall.jitter = 0.1', \
     $d3 using 1:2 with points pt 9 ps 1.2 lc rgb '#009e73' title 'wall.jitter = 0.2'
