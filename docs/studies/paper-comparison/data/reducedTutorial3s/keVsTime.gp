# KE* against time: the tutorial's ./Allrun -reduced sample (2,000 grains, the paper's depth, base
# of d_min grains; energy_alpha*.dat), run to 3.0 s (1.5 s by Allrun -reduced, then on to 3.0 s
# from its last time folder), with steadyState's 10 tau window means (steadyStateWindows_*.dat)
# and the one steady start it found (25 degrees, 0.94 s; 23 and 27 degrees still drift).
# Run in this folder: gnuplot keVsTime.gp
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 800, 560 enhanced font ",11" linewidth 1.5
} else {
    set terminal png size 800, 560
}
set output "keVsTime.png"
set title "Kinetic energy, the tutorial's reduced sample run to 3.0 s, with 10 tau window means"
set xlabel "time t [s]"
set ylabel "KE* = <E_{kin}> / (<m> g <d> / 2)"
set logscale y
set format y "10^{%L}"
set yrange [1e-2:10]
set grid
set key inside right bottom box opaque
steady25 = real(system("awk '$1 == \"steadyTime\" { sub(\";\", \"\", $2); print $2 }' steadyStateReport_alpha25"))
set arrow 1 from steady25, graph 0 to steady25, graph 1 nohead dashtype 2 linecolor rgb "#d55e00"
set label 1 "25 deg steady" at steady25, graph 0.95 offset 0.5, 0 textcolor rgb "#d55e00"
set arrow 2 from 1.5, graph 0 to 1.5, graph 1 nohead dashtype 3 linecolor rgb "gray40"
set label 2 "restart" at 1.5, graph 0.05 offset 0.5, 0 textcolor rgb "gray40"
plot \
    "energy_alpha23.dat" using 1:3 with lines linewidth 1 linecolor rgb "#f0c060" title "23 deg", \
    "energy_alpha25.dat" using 1:3 with lines linewidth 1 linecolor rgb "#f0a080" title "25 deg", \
    "energy_alpha27.dat" using 1:3 with lines linewidth 1 linecolor rgb "#80b0e0" title "27 deg", \
    "steadyStateWindows_alpha23.dat" using 2:5:($3 - $2):(0) with vectors nohead linewidth 3 linecolor rgb "#e69f00" title "window means", \
    "steadyStateWindows_alpha25.dat" using 2:5:($3 - $2):(0) with vectors nohead linewidth 3 linecolor rgb "#d55e00" notitle, \
    "steadyStateWindows_alpha27.dat" using 2:5:($3 - $2):(0) with vectors nohead linewidth 3 linecolor rgb "#0072b2" notitle
