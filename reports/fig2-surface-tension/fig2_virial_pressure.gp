# Virial pressure P0 against drop radius (fracsph report; rerun with: gnuplot fig2_virial_pressure.gp)
set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'
set output 'fig2_virial_pressure.svg'
set title 'Virial pressure P0 against drop radius' noenhanced
set xlabel 'drop radius R / h' noenhanced
set ylabel 'virial pressure P0' noenhanced
set grid
set key below noenhanced
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
$d1 << EOD
2 0.15270029096209087 0.002767667092181686
2.5 0.22234139501743921 0.0008905409201130605
3 0.16828994912600492 0.0006184057960806817
3.5 0.144995231980862 0.0005022075768479933
4 0.12181573334191527 0.00102283716898471
4.5 0.10351269504054415 0.0005054596434332414
5 0.09227452029481016 0.0004137636467558472
EOD
plot $d1 using 1:2:3 with yerrorbars pt 5 ps 1.2 lc 1 title 's_ff = 0.05'
