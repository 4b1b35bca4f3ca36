set terminal pngcairo size 1500, 450 font ",10" noenhanced
set output "againstPaper.png"
set grid
set key outside right
set xlabel "inclination [degrees]"
set multiplot layout 1,3
set title "v_s / sqrt(g <d>)"
set ylabel "v_s / sqrt(g <d>)"
plot "summary.dat" using ($1 == 0 ? $2 : 1/0):3 with linespoints title "kappaDoubled", "summary.dat" using ($1 == 1 ? $2 : 1/0):3 with linespoints title "roughness1e-1", "summary.dat" using ($1 == 2 ? $2 : 1/0):3 with linespoints title "bridgeVolume0.2", "summary.dat" using ($1 == 3 ? $2 : 1/0):3 with linespoints title "baseOfMeanGrains", "summary.dat" using ($1 == 4 ? $2 : 1/0):3 with linespoints title "defaults", "paper.dat" using 1:2 with points pointtype 7 pointsize 2 lc rgb "black" title "paper"
set title "v_s / sqrt(<d>), <d> in m (hypothesis)"
set ylabel "v_s / sqrt(<d>), <d> in m (hypothesis)"
plot "summary.dat" using ($1 == 0 ? $2 : 1/0):5 with linespoints title "kappaDoubled", "summary.dat" using ($1 == 1 ? $2 : 1/0):5 with linespoints title "roughness1e-1", "summary.dat" using ($1 == 2 ? $2 : 1/0):5 with linespoints title "bridgeVolume0.2", "summary.dat" using ($1 == 3 ? $2 : 1/0):5 with linespoints title "baseOfMeanGrains", "summary.dat" using ($1 == 4 ? $2 : 1/0):5 with linespoints title "defaults", "paper.dat" using 1:2 with points pointtype 7 pointsize 2 lc rgb "black" title "paper"
set title "solid-like fraction (shearRate)"
set ylabel "solid-like fraction (shearRate)"
plot "summary.dat" using ($1 == 0 ? $2 : 1/0):8 with linespoints title "kappaDoubled", "summary.dat" using ($1 == 1 ? $2 : 1/0):8 with linespoints title "roughness1e-1", "summary.dat" using ($1 == 2 ? $2 : 1/0):8 with linespoints title "bridgeVolume0.2", "summary.dat" using ($1 == 3 ? $2 : 1/0):8 with linespoints title "baseOfMeanGrains", "summary.dat" using ($1 == 4 ? $2 : 1/0):8 with linespoints title "defaults", "paper.dat" using 1:3 with points pointtype 7 pointsize 2 lc rgb "black" title "paper"
unset multiplot
