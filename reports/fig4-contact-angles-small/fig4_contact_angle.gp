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
0.001 128.6516353015104
0.005 119.70573228435627
0.01 110.56329518368848
0.02 90.12840310809165
0.03 75.3108681994219
0.04 48.814399413225644
0.05 10.957244972741154
EOD
$d2 << EOD
0.001 130
0.03 60
0.05 25
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc 1 title 'R/h = 1.77', \
     $d2 using 1:2 with lines lw 2 lc 2 title 'paper (s_fs = 0.001, 0.03, 0.05)'
