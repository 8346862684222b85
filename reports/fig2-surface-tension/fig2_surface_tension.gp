# Surface tension against drop radius (fracsph report; rerun with: gnuplot fig2_surface_tension.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'fig2_surface_tension.svg'
set title 'Surface tension against drop radius' noenhanced
set xlabel 'drop radius R / h' noenhanced
set ylabel 'surface tension σ' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set xrange [0<*:*]
set yrange [0<*:*]
$d1 << EOD
2 0.38378418481863746 0.003131359841257166
2.5 0.5361971906684568 0.00033945039829682004
3 0.45685288807707375 0.0007388617441377813
3.5 0.5408452402591866 0.00025086172962005037
4 0.5408844191619371 0.0003177027961954054
4.5 0.4685574561825401 0.0004566307797291529
5 0.4738119831400121 0.00033717416782815706
EOD
$d2 << EOD
3.5 0.1831537403875366 0.0009376359675938094
4 0.247736460218355 0.000736155649128134
4.5 0.2116515476726105 0.0004996201709868976
5 0.2255851672403159 0.00016720721300296853
EOD
$d3 << EOD
2 0.25
5 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 'eq. (7), sphere R − h: s_ff = 0.05', \
     $d2 using 1:2:3 with yerrorbars pt 7 ps 1.2 lc rgb '#d55e00' title 'core, sphere R − core_depth: s_ff = 0.05', \
     $d3 using 1:2 with lines lw 2 dt 2 lc rgb '#444444' title 'paper: σ = 0.25 at s_ff = 0.05'
