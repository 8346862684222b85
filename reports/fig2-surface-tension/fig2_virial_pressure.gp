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
2 0.1311044288392604 0.0018778258829584785
2.5 0.14969305996699958 0.00038877830020057745
3 0.15554982216526156 0.000256671339096196
3.5 0.11630411921796686 0.0001077094695267659
4 0.13283507399503053 0.00010594253300697375
4.5 0.10507093238960177 5.7201032921118255e-05
5 0.0929176240372469 0.00015409743260144727
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05'
