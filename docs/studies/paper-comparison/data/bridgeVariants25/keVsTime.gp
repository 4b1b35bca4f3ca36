# KE* against time for each variant (etc/diagnostics/bridgeVariants)
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 800, 560 enhanced font ",11" linewidth 1.5
} else {
    set terminal png size 800, 560
}
set output "keVsTime.png"
set title "Kinetic energy at 25 degrees: one sample, other bridge settings"
set xlabel "time t [s]"
set ylabel "KE* = <E_{kin}> / (<m> g <d> / 2)"
set logscale y
set format y "10^{%L}"
set grid
set key outside right
plot \
    "paper/postProcessing/energy/energy.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "paper", \
    "dry/postProcessing/energy/energy.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "dry", \
    "noViscous/postProcessing/energy/energy.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "noViscous", \
    "noCapillary/postProcessing/energy/energy.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "noCapillary", \
    "halfKappa/postProcessing/energy/energy.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "halfKappa", \
    "quarterKappa/postProcessing/energy/energy.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "quarterKappa", \
    "roughness1e-2/postProcessing/energy/energy.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 title "roughness1e-2"
