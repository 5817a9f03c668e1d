# horizontal phase diagram of study map-horizontal, drawn by `gnuplot phase-horizontal.gp` in this folder.
# Written by pneumap report; restyle freely. Data: phase-horizontal.dat (blocks named inside).
set terminal pngcairo size 960,620 noenhanced font 'sans,10'
set output 'phase-horizontal.png'
set title 'map-horizontal: horizontal pipe, 40 runs'
set xlabel 'solids loading (volume fraction / 0.65)'
set ylabel 'gas velocity (m/s)'
set xrange [0.04010283299136262:0.35997818590671965]
set yrange [7.5:32.5]
set xtics ("0.08" 0.08004778081346792, "0.16" 0.1599376764576785, "0.24" 0.23998545727114645, "0.32" 0.32003323808461437)
set ytics ("10" 10, "15" 15, "20" 20, "25" 25, "30" 30)
set grid front lc rgb '#dddddd'
set key outside right top box opaque
set size ratio 0.8
set style ellipse units xx
plot \
  'phase-horizontal.dat' index 0 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#2ca02c' notitle, \
  'phase-horizontal.dat' index 1 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#ff7f0e' notitle, \
  'phase-horizontal.dat' index 2 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#8c564b' notitle, \
  'phase-horizontal.dat' index 3 using ($1-0.011184585390189484):2 with points pt 9 ps 2.2 lc rgb '#2ca02c' title 'stratified', \
  'phase-horizontal.dat' index 4 using ($1-0.011184585390189484):2 with points pt 11 ps 2.2 lc rgb '#ff7f0e' title 'dunes', \
  'phase-horizontal.dat' index 5 using ($1-0.011184585390189484):2 with points pt 13 ps 2.2 lc rgb '#8c564b' title 'slug', \
  'phase-horizontal.dat' index 6 using ($1-0.011184585390189484):2 with points pt 2 ps 2.2 lc rgb '#7f7f7f' title 'unclassified', \
  'phase-horizontal.dat' index 7 using ($1+0.011184585390189484):2 with points pt 6 ps 2.2 lw 2 lc rgb '#17becf' title 'homogeneous (expected)', \
  'phase-horizontal.dat' index 8 using ($1+0.011184585390189484):2 with points pt 8 ps 2.2 lw 2 lc rgb '#2ca02c' title 'stratified (expected)', \
  'phase-horizontal.dat' index 9 using ($1+0.011184585390189484):2 with points pt 10 ps 2.2 lw 2 lc rgb '#ff7f0e' title 'dunes (expected)', \
  'phase-horizontal.dat' index 10 using ($1+0.011184585390189484):2 with points pt 12 ps 2.2 lw 2 lc rgb '#8c564b' title 'slug (expected)', \
  'phase-horizontal.dat' index 11 using 1:2:(0.038027590326644246) with ellipses lw 2 lc rgb '#2ca02c' title 'agrees with expected', \
  'phase-horizontal.dat' index 12 using 1:2:(0.038027590326644246) with ellipses lw 2 lc rgb '#d62728' title 'differs from expected'

set terminal svg size 960,620 dynamic noenhanced font 'sans,10' background rgb 'white'
set output 'phase-horizontal.svg'
set title 'map-horizontal: horizontal pipe, 40 runs'
set xlabel 'solids loading (volume fraction / 0.65)'
set ylabel 'gas velocity (m/s)'
set xrange [0.04010283299136262:0.35997818590671965]
set yrange [7.5:32.5]
set xtics ("0.08" 0.08004778081346792, "0.16" 0.1599376764576785, "0.24" 0.23998545727114645, "0.32" 0.32003323808461437)
set ytics ("10" 10, "15" 15, "20" 20, "25" 25, "30" 30)
set grid front lc rgb '#dddddd'
set key outside right top box opaque
set size ratio 0.8
set style ellipse units xx
plot \
  'phase-horizontal.dat' index 0 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#2ca02c' notitle, \
  'phase-horizontal.dat' index 1 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#ff7f0e' notitle, \
  'phase-horizontal.dat' index 2 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#8c564b' notitle, \
  'phase-horizontal.dat' index 3 using ($1-0.011184585390189484):2 with points pt 9 ps 2.2 lc rgb '#2ca02c' title 'stratified', \
  'phase-horizontal.dat' index 4 using ($1-0.011184585390189484):2 with points pt 11 ps 2.2 lc rgb '#ff7f0e' title 'dunes', \
  'phase-horizontal.dat' index 5 using ($1-0.011184585390189484):2 with points pt 13 ps 2.2 lc rgb '#8c564b' title 'slug', \
  'phase-horizontal.dat' index 6 using ($1-0.011184585390189484):2 with points pt 2 ps 2.2 lc rgb '#7f7f7f' title 'unclassified', \
  'phase-horizontal.dat' index 7 using ($1+0.011184585390189484):2 with points pt 6 ps 2.2 lw 2 lc rgb '#17becf' title 'homogeneous (expected)', \
  'phase-horizontal.dat' index 8 using ($1+0.011184585390189484):2 with points pt 8 ps 2.2 lw 2 lc rgb '#2ca02c' title 'stratified (expected)', \
  'phase-horizontal.dat' index 9 using ($1+0.011184585390189484):2 with points pt 10 ps 2.2 lw 2 lc rgb '#ff7f0e' title 'dunes (expected)', \
  'phase-horizontal.dat' index 10 using ($1+0.011184585390189484):2 with points pt 12 ps 2.2 lw 2 lc rgb '#8c564b' title 'slug (expected)', \
  'phase-horizontal.dat' index 11 using 1:2:(0.038027590326644246) with ellipses lw 2 lc rgb '#2ca02c' title 'agrees with expected', \
  'phase-horizontal.dat' index 12 using 1:2:(0.038027590326644246) with ellipses lw 2 lc rgb '#d62728' title 'differs from expected'

unset output
