# Error against run time (droplet_radius_h) (fracsph report; rerun with: gnuplot convergence.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set output 'convergence.svg'
set title 'Error against run time (droplet_radius_h)' noenhanced
set xlabel 'wall seconds' noenhanced
set ylabel 'relative error of contact_angle_deg' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set logscale x
set logscale y
$d1 << EOD
22.57380175590515 0.06645898688953063
68.00209617614746 0.017817909464450613
119.88160848617554 0.0067162560335191045
EOD
plot $d1 using 1:2 with points pt 5 ps 1.2 lc 1 title 'relative error vs finest'
