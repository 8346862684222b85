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
0.001 127.82107779642513
0.005 119.58485129108553
0.01 110.81849185341558
0.02 88.94755571124952
0.03 74.73390977366147
0.04 47.54844404018379
0.05 10.69679339398699
EOD
$d2 << EOD
0.001 129.0748606441534
0.005 120.26636132410374
0.01 110.16480003646053
0.02 89.99311688103977
0.03 70.93452051841426
0.04 44.33492146181277
0.05 4.0936665994471575
EOD
$d3 << EOD
0.001 123.97769744776188
0.005 116.69066581727934
0.01 106.86773590426458
0.02 92.79974617220321
0.03 71.40949498349345
0.04 38.72802751768203
0.05 4.830825078343378
EOD
$d4 << EOD
0.001 130
0.03 60
0.05 25
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc 1 title 'R/h = 1.77', \
     $d2 using 1:2 with points pt 7 ps 1.2 lc 2 title 'R/h = 2.5', \
     $d3 using 1:2 with points pt 9 ps 1.2 lc 3 title 'R/h = 3.5', \
     $d4 using 1:2 with lines lw 2 lc 4 title 'paper (s_fs = 0.001, 0.03, 0.05)'
