# steadyState -plot: the kinetic energy and the plug boundary with their window means and the
# detected start of the steady state (physics.md 7.1).
#   gnuplot -c steadyState.gp ENERGY WINDOWS BOUNDARY OUTDIR [STEADY_TIME]
# ENERGY: postProcessing/energy/energy.dat (columns time kineticEnergy normalizedKE ...);
# WINDOWS: steadyState's windows.dat (columns window start end keSamples keMean keError keChange
# keSteady boundarySamples boundaryMean boundarySpread boundaryStable); BOUNDARY: layerProfile's
# timeSeries/boundary.dat or "" (column 6 boundaryHeightByD); OUTDIR gets steadyState.png;
# STEADY_TIME: drawn as a dashed line when given.
if (ARGC < 4) { print "usage: gnuplot -c steadyState.gp ENERGY WINDOWS BOUNDARY OUTDIR [STEADY_TIME]"; exit status 2 }
energy = ARG1
windows = ARG2
boundary = ARG3
outdir = ARG4
steady = (ARGC >= 5 && strlen(ARG5) > 0) ? real(ARG5) : NaN
dir = system("dirname '".ARG0."'")

width = 800; height = (strlen(boundary) > 0) ? 900 : 560
load dir."/pngTerminal.gp"
set output outdir."/steadyState.png"
set grid
if (steady == steady) {
    set arrow 1 from first steady, graph 0 to first steady, graph 1 nohead dashtype 2 linecolor rgb "gray30"
    set label 1 "steady" at first steady, graph 0.95 offset 0.5, 0 textcolor rgb "gray30"
}
# Window means as horizontal steps: from start (2) to end (3) at the mean.
if (strlen(boundary) > 0) { set multiplot layout 2, 1 }
set title "Kinetic energy and its window means"
set xlabel "time t [s]"
set ylabel "<E> / (<m> g <d> / 2)"
set key top left box opaque
plot energy using 1:3 with lines linecolor rgb "gray60" title "energy.dat", \
     windows using 2:5:($3 - $2):(0) with vectors nohead linewidth 3 linecolor rgb "dark-blue" title "window mean", \
     windows using (0.5 * ($2 + $3)):5:6 with yerrorbars pointtype 7 pointsize 0.5 linecolor rgb "dark-blue" notitle
if (strlen(boundary) > 0) {
    set title "Plug boundary and its window means"
    set ylabel "boundary height above the base / <d>"
    plot boundary using 1:6 with linespoints pointtype 6 linecolor rgb "gray50" title "boundary.dat", \
         windows using 2:10:($3 - $2):(0) with vectors nohead linewidth 3 linecolor rgb "dark-red" title "window mean"
    unset multiplot
}
set output
