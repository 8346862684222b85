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
2 0.13144092236998162 0.0018830292980423432
2.5 0.1853303740157804 0.0004812275542572634
3 0.23066610326409578 0.00038052091772622755
3.5 0.20230931848345457 0.00018732830789718714
4 0.26309847006264214 0.00020985707698487562
4.5 0.23450827407239883 0.00012754322840667688
5 0.23000452015001416 0.00038134002455306355
EOD
$d2 << EOD
2 0.25
5 0.25
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 's_ff = 0.05', \
     $d2 using 1:2 with lines lw 2 dt 2 lc rgb '#444444' title 'paper: σ = 0.25 at s_ff = 0.05'
