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
0.7071067811865475 0.015814359050181727
0.7071067811865475 0.08442255866181587
0.7071067811865475 0.19105739208501052
1 0.012273016422018218
3 0.038986164865571396
0.7071067811865475 0.0019154736819553175
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#999999' title 'excluded from the fits'
