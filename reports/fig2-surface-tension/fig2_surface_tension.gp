# Surface tension against drop radius (fracsph report; rerun with: gnuplot fig2_surface_tension.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set output 'fig2_surface_tension.svg'
set title 'Surface tension against drop radius' noenhanced
set xlabel 'drop radius R / h' noenhanced
set ylabel 'surface tension sigma' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
$d1 << EOD
2 0.15279770455507768 0.0027682730426216444
2.5 0.2747275171374087 0.0010985005518477796
3 0.2490978032651258 0.0009154882068302168
3.5 0.25175508451514406 0.0008722465252829978
4 0.24085115628433182 0.002022411912214397
4.5 0.2306301111602352 0.001126236467020709
5 0.22801760096248874 0.001022253608231527
EOD
$d2 << EOD
2 0.25
5 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc 1 title 's_ff = 0.05', \
     $d2 using 1:2 with lines lw 2 lc 2 title 'paper (s_ff = 0.05): 0.25'
