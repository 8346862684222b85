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
3 0.2515060966122539 0.002162927707364085
3 0.2490978032651258 0.0009154882068302168
3 0.2539406713018675 0.0028871025830575084
3 0.25179492800192366 0.0014892194031379802
EOD
$d2 << EOD
2.5 0.25
3.5 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc 1 title 's_ff = 0.05', \
     $d2 using 1:2 with lines lw 2 lc 2 title 'paper (s_ff = 0.05): 0.25'
