# Static contact angle against fluid–solid strength (fracsph report; rerun with: gnuplot fig4_contact_angle.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'fig4_contact_angle.svg'
set title 'Static contact angle against fluid–solid strength' noenhanced
set xlabel 'fluid–solid strength s_fs' noenhanced
set ylabel 'contact angle θ (°)' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set xrange [0<*:*]
set yrange [0<*:*]
$d1 << EOD
0.03 70.38222457583547
0.03 69.8564787813032
0.03 70.44874207603972
EOD
$d2 << EOD
0.03 74.99474868602726
0.03 75.48375097690464
0.03 73.84386946356395
EOD
$d3 << EOD
0.03 77.89504605402114
0.03 77.5666359740796
0.03 77.88153755758954
EOD
$d4 << EOD
0.03 80.59208001928741
0.03 79.4358621162172
0.03 78.29474483901542
EOD
$d5 << EOD
0.03 80.4941977124198
0.03 79.91576779077455
0.03 80.66997849151097
EOD
$d6 << EOD
0.03 76.51704434097266 0.9931151562596002
EOD
$d7 << EOD
0.001 130 10
0.03 60 0
0.05 25 0
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'R / h = 1.5', \
     $d2 using 1:2 with points pt 7 ps 1.2 lc rgb '#d55e00' title 'R / h = 2', \
     $d3 using 1:2 with points pt 9 ps 1.2 lc rgb '#009e73' title 'R / h = 2.5', \
     $d4 using 1:2 with points pt 11 ps 1.2 lc rgb '#cc79a7' title 'R / h = 3', \
     $d5 using 1:2 with points pt 13 ps 1.2 lc rgb '#e69f00' title 'R / h = 4', \
     $d6 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#000000' title 'mean per system (settled drops)', \
     $d7 using 1:2:3 with yerrorlines lw 2 dt 2 pt 6 ps 1.2 lc rgb '#444444' title 'paper: 120–140° at s_fs = 0.001, 60° at 0.03, 25° at 0.05'
