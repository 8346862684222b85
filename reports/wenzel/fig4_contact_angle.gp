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
0.032 77.61417438209315
0.032 70.94817430229313
0.032 66.02754004685495
0.032 60.48881645749912
0.032 62.99639528917893
0.032 53.99512124768969
0.032 66.34705953558206
0.032 52.08670737906115
0.02 116.37565563094944
0.02 115.12551833542481
0.02 113.06177649902268
0.02 112.61087992312684
0.02 128.77110435352805
0.02 128.40551791031288
0.02 108.72494065129514
0.02 108.67305428526737
EOD
$d2 << EOD
0.02 116.46855594861591 2.8122099000278533
0.032 67.40369333558355 2.4971139320877134
EOD
$d3 << EOD
0.001 130 10
0.03 60 0
0.05 25 0
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc rgb '#0072b2' title 'R / h = 5', \
     $d2 using 1:2:3 with yerrorbars pt 7 ps 1.2 lc rgb '#000000' title 'mean per system (settled drops)', \
     $d3 using 1:2:3 with yerrorlines lw 2 dt 2 pt 6 ps 1.2 lc rgb '#444444' title 'paper: 120–140° at s_fs = 0.001, 60° at 0.03, 25° at 0.05'
