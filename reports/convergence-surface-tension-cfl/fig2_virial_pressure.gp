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
3 0.16991713964399455 0.001461546272741799
3 0.16828994912600492 0.0006184057960806817
3 0.1715632468206047 0.0019510956652161833
3 0.17011282986688345 0.0010058781589666738
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc 1 title 's_ff = 0.05'
