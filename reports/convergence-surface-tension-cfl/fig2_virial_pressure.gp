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
3 0.17119027932113265 0.00019078981600244882
3 0.1711564513772359 0.00020489304169920173
3 0.17115433110044945 0.00021095674387387275
3 0.17115308680999705 0.000211035839434756
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05'
