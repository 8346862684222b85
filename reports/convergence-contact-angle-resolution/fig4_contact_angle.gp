# Static contact angle against fluid-solid strength (fracsph report; rerun with: gnuplot fig4_contact_angle.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set output 'fig4_contact_angle.svg'
set title 'Static contact angle against fluid-solid strength' noenhanced
set xlabel 's_fs' noenhanced
set ylabel 'contact angle theta (deg)' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
$d1 << EOD
0.03 78.88157029908004
EOD
$d2 << EOD
0.03 75.28379052930171
EOD
$d3 << EOD
0.03 73.46909955266894
EOD
$d4 << EOD
0.03 73.9658732954641
EOD
$d5 << EOD
0.001 130
0.03 60
0.05 25
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc 1 title 'R/h = 1.5', \
     $d2 using 1:2 with points pt 7 ps 1.2 lc 2 title 'R/h = 2', \
     $d3 using 1:2 with points pt 9 ps 1.2 lc 3 title 'R/h = 2.5', \
     $d4 using 1:2 with points pt 11 ps 1.2 lc 4 title 'R/h = 3', \
     $d5 using 1:2 with lines lw 2 lc 5 title 'paper (s_fs = 0.001, 0.03, 0.05)'
