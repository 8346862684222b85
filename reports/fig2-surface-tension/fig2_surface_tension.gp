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
2 0.5971036707055043 0.00028742577127106617
2.5 0.5572873478557213 0.0001377978081497456
3 0.4773211984345595 0.00018995098787435148
3.5 0.5788180847359491 0.00011588218140187757
4 0.5855696482747612 0.0003419961196889765
4.5 0.4980763884282819 7.344092132973553e-05
5 0.5125979241757228 0.00020195315056763437
EOD
$d2 << EOD
4 0.262805688627417 0.001706570989709568
4.5 0.22509665929762168 0.0002911010246055535
5 0.24738831856797058 0.00037809254376379475
EOD
$d3 << EOD
2 0.25
5 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 'eq. (7), sphere R − h: s_ff = 0.05', \
     $d2 using 1:2:3 with yerrorbars pt 7 ps 1.2 lc rgb '#d55e00' title 'core, sphere R − core_depth: s_ff = 0.05', \
     $d3 using 1:2 with lines lw 2 dt 2 lc rgb '#444444' title 'paper: σ = 0.25 at s_ff = 0.05'
