# Capillary number against Bo sin α (fracsph report; rerun with: gnuplot fig5_scaling.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set encoding utf8
set output 'fig5_scaling.svg'
set title 'Capillary number against Bo sin α' noenhanced
set xlabel 'Bo sin α' noenhanced
set ylabel 'capillary number Ca' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set xrange [0<*:*]
set yrange [0<*:*]
$d1 << EOD
0.8660254037844386 0.022057947609274955 3.2928529173735694e-05
EOD
$d2 << EOD
0.8660254037844386 0.02446178134586543 4.7578278012832845e-05
EOD
$d3 << EOD
0.8660254037844386 0.02464534975146441 0.00022588009860402715
EOD
$d4 << EOD
0.8660254037844386 0.018754690386636713
EOD
$d5 << EOD
0 0
0.8660254037844386 0.0017320508075688772
EOD
$d6 << EOD
0 0
0.8660254037844386 0.002598076211353316
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc rgb '#0072b2' title 'fluid.viscosity = 0.1', \
     $d2 using 1:2:3 with yerrorbars pt 7 ps 1.2 lc rgb '#d55e00' title 'fluid.viscosity = 0.3', \
     $d3 using 1:2:3 with yerrorbars pt 9 ps 1.2 lc rgb '#009e73' title 'fluid.viscosity = 1', \
     $d4 using 1:2 with points pt 11 ps 1.2 lc rgb '#999999' title 'excluded from the fits', \
     $d5 using 1:2 with lines lw 2 dt 2 lc rgb '#444444' title 'paper: Ca / (Bo sin α) = 0.002–0.003', \
     $d6 using 1:2 with lines lw 2 dt 2 lc rgb '#444444' notitle
