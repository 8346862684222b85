# Surface tension against drop radius (fracsph report; rerun with: gnuplot fig2_surface_tension.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'fig2_surface_tension.svg'
set title 'Surface tension against drop radius' noenhanced
set xlabel 'drop radius R / h' noenhanced
set ylabel 'surface tension σ' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set xrange [0<*:*]
set yrange [0<*:*]
$d1 << EOD
2 0.26393825104182467 0.0006947755466866503
2.5 0.2599963424761054 0.00027310304435656184
3 0.25511023003548816 0.00030568389460178166
3.5 0.23401489891940502 4.2848117009994325e-05
4 0.25962867023404024 8.316834885176254e-05
4.5 0.2181536142526349 0.00010779688276231593
5 0.2333546134625359 0.000122721053909621
EOD
$d2 << EOD
2 0.25
5 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05', \
     $d2 using 1:2 with lines lw 2 dt 2 lc rgb '#444444' title 'paper: σ = 0.25 at s_ff = 0.05'
