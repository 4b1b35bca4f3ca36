# KE* against time on the reduced study's sample (2,000 grains, the paper's depth) glued on bases of
# different grain diameters (baseGlueDict's baseDiameter): at 23 degrees with delta_0 = 0.1 <d> on
# 1.6 mm (the default: the largest grain), 1.07 mm (<d>) and 0.8 mm (d_min) grains, and on the
# 0.8 mm base with the paper's parameters as physics.md reads them (delta_0 = 1e-3 <d>) at 23, 25
# and 27 degrees. Run in this folder: gnuplot keVsTime.gp
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 800, 560 enhanced font ",11" linewidth 1.5
} else {
    set terminal png size 800, 560
}
set output "keVsTime.png"
set title "Kinetic energy against the base grains' diameter, reduced sample"
set xlabel "time t [s]"
set ylabel "KE* = <E_{kin}> / (<m> g <d> / 2)"
set logscale y
set format y "10^{%L}"
set yrange [1e-6:*]
set grid
set key inside right bottom box opaque
plot \
    "energy_base1.6_delta0.1_a23.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 linecolor rgb "#9400d3" dashtype 2 title "23 deg, base 1.6 mm, {/Symbol d}_0 = 0.1 <d>", \
    "energy_base1.07_delta0.1_a23.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 linecolor rgb "#009e73" dashtype 3 title "23 deg, base 1.07 mm, {/Symbol d}_0 = 0.1 <d>", \
    "energy_base0.8_delta0.1_a23.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 linecolor rgb "#56b4e9" dashtype 4 title "23 deg, base 0.8 mm, {/Symbol d}_0 = 0.1 <d>", \
    "energy_base0.8_a23.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 linecolor rgb "#e69f00" title "23 deg, base 0.8 mm, paper", \
    "energy_base0.8_a25.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 linecolor rgb "#d55e00" title "25 deg, base 0.8 mm, paper", \
    "energy_base0.8_a27.dat" using 1:($3 > 0 ? $3 : 1/0) with lines linewidth 2 linecolor rgb "#0072b2" title "27 deg, base 0.8 mm, paper"
