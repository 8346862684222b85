# Surface tension of planar films against the attraction's strength (fracsph report; rerun with: gnuplot film_surface_tension.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'film_surface_tension.svg'
set title 'Surface tension of planar films against the attraction''s strength' noenhanced
set xlabel 'fluid.far_attraction K' noenhanced
set ylabel 'surface tension σ' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set xrange [0<*:*]
set yrange [0<*:*]
$d1 << EOD
0.006 0.1892748344571967 4.494732573671254e-05
0.007 0.21967973998675677 0.00010039553507122008
0.0079282 0.24819512392383644 6.186223996840288e-05
0.009 0.27446285820761274 4.8595385958652636e-05
EOD
$d2 << EOD
0.006 0.25
0.009 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 'film_h = 9', \
     $d2 using 1:2 with lines lw 2 dt 2 lc rgb '#444444' title 'paper: σ = 0.25'
