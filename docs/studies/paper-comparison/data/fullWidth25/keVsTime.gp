# Kinetic energy per grain (over <m> g <d>/2) against time at 25 degrees, wet: the paper's full
# width (27 <d>, 19,628 grains) against the reduced box (8.6 <d>, 2,000 grains).
#   cd docs/studies/paper-comparison/data/fullWidth25 && gnuplot keVsTime.gp
width = 800; height = 560
load "../../plot/pngTerminal.gp"
set output "keVsTime.png"
set title "Wet flow at 25 degrees: full width against the reduced box"
set xlabel "time t [s]"
set ylabel "KE* = <E_kin> / (<m> g <d> / 2)"
set logscale y
set format y "10^{%L}"
set yrange [1e-6:1]
set grid
set key top right box opaque
plot "energy.dat" using 1:3 with lines linewidth 2 title "27 <d> wide, 19,628 grains", \
     "../wetInclinedPlaneReduced/energy_alpha25.dat" using 1:3 with lines linewidth 2 title "8.6 <d> wide, 2,000 grains"
