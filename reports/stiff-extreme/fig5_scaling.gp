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
0.7071067811865475 0.015978732749587422
0.7071067811865475 0.06591158382183504
0.7071067811865475 0.1442055690466909
1 0.012169873333675543
3 0.037236922909131207
0.7071067811865475 0.0012683711656295614
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#999999' title 'excluded from the fits'
