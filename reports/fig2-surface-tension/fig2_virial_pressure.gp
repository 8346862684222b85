# Virial pressure P₀ against drop radius (fracsph report; rerun with: gnuplot fig2_virial_pressure.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'fig2_virial_pressure.svg'
set title 'Virial pressure P₀ against drop radius' noenhanced
set xlabel 'drop radius R / h' noenhanced
set ylabel 'virial pressure P₀' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set xrange [0<*:*]
set yrange [0<*:*]
$d1 << EOD
2 0.2623206273117375 0.0006919653904924752
2.5 0.2090561711906222 0.00021962666182064953
3 0.1711564513772359 0.00020489304169920173
3.5 0.1337884628545563 2.4494036891568193e-05
4 0.13033755931408433 4.160441616543343e-05
4.5 0.09715903853198866 4.8002509288790237e-05
5 0.09370247091754233 4.9212035965324986e-05
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05'
