# KE* against time: the reduced study's sample with the lubrication cut-off delta_0 = 0.1 <d>
# (roughness 1.07388e-4 m) at 23, 25 and 27 degrees, and at 23 degrees dry and without the
# viscous force (delta_0 = 1e-3 <d>) and with half the pull (delta_0 = 0.1 <d>).
# Run in this folder: gnuplot keVsTime.gp
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 800, 560 enhanced font ",11" linewidth 1.5
} else {
    set terminal png size 800, 560
}
set output "keVsTime.png"
set title "Kinetic energy, reduced sample, delta_0 = 0.1 <d>"
set xlabel "time t [s]"
set ylabel "KE* = <E_{kin}> / (<m> g <d> / 2)"
set logscale y
set format y "10^{%L}"
set grid
set key outside right
plot \
    "energy_alpha23.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "23 deg", \
    "energy_alpha25.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "25 deg", \
    "energy_alpha27.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "27 deg", \
    "energy_dry23.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 dashtype 2 title "23 deg dry", \
    "energy_noViscous23.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 dashtype 3 title "23 deg, no viscous force", \
    "energy_halfKappa23.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 dashtype 4 title "23 deg, half the pull"
