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
3 0.1556127342015093 0.0002226354492684743
3 0.15554982216526156 0.000256671339096196
3 0.155325164295192 0.000274324161102901
3 0.15528976287889085 0.0002997659328542027
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05'
