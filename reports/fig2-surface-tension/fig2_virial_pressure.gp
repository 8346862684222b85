# Virial pressure P0 against drop radius (fracsph report; rerun with: gnuplot fig2_virial_pressure.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set output 'fig2_virial_pressure.svg'
set title 'Virial pressure P0 against drop radius' noenhanced
set xlabel 'drop radius R / h' noenhanced
set ylabel 'virial pressure P0' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
$d1 << EOD
2 0.10855946745671798 0.003383457700464792
2.5 0.22600738992291 0.0004859662754811694
3 0.1701301784570921 0.0010872162981908655
3.5 0.14463619915967363 0.00023182272917614965
4 0.12066710730182376 0.001045879506295497
4.5 0.10142525222723997 0.000712535645941855
5 0.0930355928638111 0.00045832932416382306
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc 1 title 's_ff = 0.05'
