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
2 0.5960537967104685 0.00028692887320962347
2.5 0.44947999488383883 0.00011096055614549334
3 0.32096169059569524 0.0001268536575769977
3.5 0.33159776408416947 6.644295658903524e-05
4 0.29446119224149386 0.00017161154830569147
4.5 0.22213907382145384 3.2245327450025544e-05
5 0.20608459952727964 8.089412376083019e-05
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05'
