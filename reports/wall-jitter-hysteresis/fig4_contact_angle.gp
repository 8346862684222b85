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
0.03 70.81132943438433
0.03 71.64998135348657
0.03 69.8163098300323
0.03 78.81003370135687
0.03 79.05256724992502
0.03 78.36780586014393
EOD
$d2 << EOD
0.03 77.26279345436484
0.03 76.87509097445262
0.03 75.75381324696194
0.03 81.56436217576857
0.03 80.84186576934238
0.03 80.54368772266658
EOD
$d3 << EOD
0.03 76.77913673107383 1.158274673534644
EOD
$d4 << EOD
0.001 130 10
0.03 60 0
0.05 25 0
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'R / h = 2', \
     $d2 using 1:2 with points pt 7 ps 1.2 lc rgb '#d55e00' title 'R / h = 3', \
     $d3 using 1:2:3 with yerrorbars pt 9 ps 1.2 lc rgb '#000000' title 'mean per system (settled drops)', \
     $d4 using 1:2:3 with yerrorlines lw 2 dt 2 pt 6 ps 1.2 lc rgb '#444444' title 'paper: 120–140° at s_fs = 0.001, 60° at 0.03, 25° at 0.05'
