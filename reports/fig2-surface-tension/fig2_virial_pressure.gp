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
2 0.38333007719361256 0.003122730504172495
2.5 0.4265184203262655 0.00026950799466862665
3 0.30429054308204734 0.0004925395313774531
3.5 0.3073800209582897 0.00014410508007825192
4 0.27111641888805116 0.00015997263928705166
4.5 0.20833921199430266 0.00020214398069958426
5 0.19018074840286187 0.0001350772635083404
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05'
