# KE* against time: the tutorial's ./Allrun -reduced (2,000 grains, the paper's depth, base of
# d_min grains, 1.5 s per angle; energy_alpha*.dat) beside the 3.0 s runs of the same physics on
# another sample of the same settings (../baseDiameter/energy_base0.8_a*.dat).
# Run in this folder: gnuplot keVsTime.gp
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 800, 560 enhanced font ",11" linewidth 1.5
} else {
    set terminal png size 800, 560
}
set output "keVsTime.png"
set title "Kinetic energy, reduced study: the tutorial's run and a 3.0 s run on another sample"
set xlabel "time t [s]"
set ylabel "KE* = <E_{kin}> / (<m> g <d> / 2)"
set logscale y
set format y "10^{%L}"
set yrange [1e-2:*]
set grid
set key inside right bottom box opaque
plot \
    "energy_alpha23.dat" using 1:3 with lines linewidth 2 linecolor rgb "#e69f00" title "23 deg, Allrun -reduced", \
    "energy_alpha25.dat" using 1:3 with lines linewidth 2 linecolor rgb "#d55e00" title "25 deg, Allrun -reduced", \
    "energy_alpha27.dat" using 1:3 with lines linewidth 2 linecolor rgb "#0072b2" title "27 deg, Allrun -reduced", \
    "../baseDiameter/energy_base0.8_a23.dat" using 1:3 with lines linewidth 1 linecolor rgb "#e69f00" dashtype 2 title "23 deg, other sample", \
    "../baseDiameter/energy_base0.8_a25.dat" using 1:3 with lines linewidth 1 linecolor rgb "#d55e00" dashtype 2 title "25 deg, other sample", \
    "../baseDiameter/energy_base0.8_a27.dat" using 1:3 with lines linewidth 1 linecolor rgb "#0072b2" dashtype 2 title "27 deg, other sample"
