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
0.8660254037844386 0.019147381899848777
0.8660254037844386 0.017984923201257413
0.8660254037844386 0.016342892235881628
0.8660254037844386 0.015146554248811154
0.8660254037844386 0.013784481332093288
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#999999' title 'excluded from the fits'
