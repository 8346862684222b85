# Capillary number against Bo sin α (fracsph report; rerun with: gnuplot fig5_scaling.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'fig5_scaling.svg'
set title 'Capillary number against Bo sin α' noenhanced
set xlabel 'Bo sin α' noenhanced
set ylabel 'capillary number Ca' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set xrange [0<*:*]
set yrange [0<*:*]
$d1 << EOD
0.7071067811865475 0.011878938305040112
0.7071067811865475 0.08357028480587399
0.7071067811865475 0.14420259129941582
1 0.012082085633451003
3 0.03848243792774857
0.7071067811865475 0.0008947571497432856
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#999999' title 'excluded from the fits'
