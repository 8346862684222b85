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
3 0.25516073266181805 0.0002847365873553538
3 0.25511023003548816 0.00030568389460178166
3 0.2551071099485115 0.0003147363444653085
3 0.2551052746831492 0.0003148692977245002
EOD
$d2 << EOD
2.5 0.25
3.5 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05', \
     $d2 using 1:2 with lines lw 2 dt 2 lc rgb '#444444' title 'paper: σ = 0.25 at s_ff = 0.05'
