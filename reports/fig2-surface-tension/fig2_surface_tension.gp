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
2 0.10863248252705598 0.0033862879335291728
2.5 0.27925431657115574 0.000600032363855281
3 0.25181958711183433 0.0016089336741076465
3.5 0.2511315677873261 0.0004022960317820161
4 0.23858200211564867 0.0020679976941582563
4.5 0.22597933854669197 0.0015876533188769705
5 0.22989717426616532 0.0011326050846446729
EOD
$d2 << EOD
2 0.25
5 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc 1 title 's_ff = 0.05', \
     $d2 using 1:2 with lines lw 2 lc 2 title 'paper (s_ff = 0.05): 0.25'
