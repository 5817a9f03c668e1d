# vertical phase diagram of study map-vertical, drawn by `gnuplot phase-vertical.gp` in this folder.
# Written by pneumap report; restyle freely. Data: phase-vertical.dat (blocks named inside).
set terminal pngcairo size 960,620 noenhanced font 'sans,10'
set output 'phase-vertical.png'
set title 'map-vertical: vertical pipe, 48 runs'
set xlabel 'solids loading (volume fraction / 0.65)'
set ylabel 'gas velocity (m/s)'
set xrange [0.04010283299136262:0.35997818590671965]
set yrange [13:25]
set xtics ("0.08" 0.08004778081346792, "0.16" 0.1599376764576785, "0.24" 0.23998545727114645, "0.32" 0.32003323808461437)
set ytics ("14" 14, "16" 16, "18" 18, "20" 20, "22" 22, "24" 24)
set grid front lc rgb '#dddddd'
set key outside right top box opaque
set size ratio 0.8
set style ellipse units xx
plot \
  'phase-vertical.dat' index 0 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#1f77b4' notitle, \
  'phase-vertical.dat' index 1 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#d62728' notitle, \
  'phase-vertical.dat' index 2 using ($1-0.011184585390189484):2 with points pt 7 ps 2.2 lc rgb '#1f77b4' title 'dispersed', \
  'phase-vertical.dat' index 3 using ($1-0.011184585390189484):2 with points pt 5 ps 2.2 lc rgb '#d62728' title 'plug', \
  'phase-vertical.dat' index 4 using ($1-0.011184585390189484):2 with points pt 2 ps 2.2 lc rgb '#7f7f7f' title 'unclassified', \
  'phase-vertical.dat' index 5 using ($1+0.011184585390189484):2 with points pt 6 ps 2.2 lw 2 lc rgb '#1f77b4' title 'dispersed (expected)', \
  'phase-vertical.dat' index 6 using ($1+0.011184585390189484):2 with points pt 4 ps 2.2 lw 2 lc rgb '#d62728' title 'plug (expected)', \
  'phase-vertical.dat' index 7 using 1:2:(0.038027590326644246) with ellipses lw 2 lc rgb '#2ca02c' title 'agrees with expected', \
  'phase-vertical.dat' index 8 using 1:2:(0.038027590326644246) with ellipses lw 2 lc rgb '#d62728' title 'differs from expected'

set terminal svg size 960,620 dynamic noenhanced font 'sans,10' background rgb 'white'
set output 'phase-vertical.svg'
set title 'map-vertical: vertical pipe, 48 runs'
set xlabel 'solids loading (volume fraction / 0.65)'
set ylabel 'gas velocity (m/s)'
set xrange [0.04010283299136262:0.35997818590671965]
set yrange [13:25]
set xtics ("0.08" 0.08004778081346792, "0.16" 0.1599376764576785, "0.24" 0.23998545727114645, "0.32" 0.32003323808461437)
set ytics ("14" 14, "16" 16, "18" 18, "20" 20, "22" 22, "24" 24)
set grid front lc rgb '#dddddd'
set key outside right top box opaque
set size ratio 0.8
set style ellipse units xx
plot \
  'phase-vertical.dat' index 0 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#1f77b4' notitle, \
  'phase-vertical.dat' index 1 using 1:2:3:4:5:6 with boxxyerror fs transparent solid 0.12 noborder lc rgb '#d62728' notitle, \
  'phase-vertical.dat' index 2 using ($1-0.011184585390189484):2 with points pt 7 ps 2.2 lc rgb '#1f77b4' title 'dispersed', \
  'phase-vertical.dat' index 3 using ($1-0.011184585390189484):2 with points pt 5 ps 2.2 lc rgb '#d62728' title 'plug', \
  'phase-vertical.dat' index 4 using ($1-0.011184585390189484):2 with points pt 2 ps 2.2 lc rgb '#7f7f7f' title 'unclassified', \
  'phase-vertical.dat' index 5 using ($1+0.011184585390189484):2 with points pt 6 ps 2.2 lw 2 lc rgb '#1f77b4' title 'dispersed (expected)', \
  'phase-vertical.dat' index 6 using ($1+0.011184585390189484):2 with points pt 4 ps 2.2 lw 2 lc rgb '#d62728' title 'plug (expected)', \
  'phase-vertical.dat' index 7 using 1:2:(0.038027590326644246) with ellipses lw 2 lc rgb '#2ca02c' title 'agrees with expected', \
  'phase-vertical.dat' index 8 using 1:2:(0.038027590326644246) with ellipses lw 2 lc rgb '#d62728' title 'differs from expected'

unset output
