# steadyState -plot: the kinetic energy and the plug boundary with their window means and the
# detected start of the steady state (docs/physics.md 7.1).
#   gnuplot -c steadyState.gp ENERGY WINDOWS BOUNDARY OUTDIR [STEADY_TIME]
# ENERGY: postProcessing/energy/energy.dat (columns time kineticEnergy normalizedKE ...);
# WINDOWS: steadyState's windows.dat (columns window start end keSamples keMean keError keChange
# keSteady boundarySamples boundaryMean boundarySpread boundaryStable); BOUNDARY: layerProfile's
# timeSeries/boundary.dat or "" (column 6 boundaryHeightByD); OUTDIR gets steadyState.png;
# STEADY_TIME: drawn as a dashed line when given ("" for none); AVERAGE_FROM: the report's
# averageFrom; when given, the least-squares line through the means of the windows that start there
# or later (those averaged) is drawn over their centres, labelled with its change over them (the
# report's averagedKETrend, relative to the mean, and averagedBoundaryTrend, in <d>).
if (ARGC < 4) { print "usage: gnuplot -c steadyState.gp ENERGY WINDOWS BOUNDARY OUTDIR [STEADY_TIME [AVERAGE_FROM]]"; exit status 2 }
energy = ARG1
windows = ARG2
boundary = ARG3
outdir = ARG4
steady = (ARGC >= 5 && strlen(ARG5) > 0) ? real(ARG5) : NaN
from = (ARGC >= 6 && strlen(ARG6) > 0) ? real(ARG6) : NaN
dir = system("dirname '".ARG0."'")

width = 800; height = (strlen(boundary) > 0) ? 900 : 560
load dir."/pngTerminal.gp"
set output outdir."/steadyState.png"
set grid
if (steady == steady) {
    set arrow 1 from first steady, graph 0 to first steady, graph 1 nohead dashtype 2 linecolor rgb "gray30"
    set label 1 "steady" at first steady, graph 0.95 offset 0.5, 0 textcolor rgb "gray30"
}
# The least-squares line (gnuplot's stats) through the finite means in column c of the windows
# averaged: a + b t over [t0, t1], the first and last centre, through n windows of mean m (n = 0:
# fewer than three, or no AVERAGE_FROM).
averagedCentre(c) = ($2 >= from - 1e-9 * abs(from) && column(c) == column(c)) ? 0.5 * ($2 + $3) : NaN
keN = 0; boundaryN = 0
if (from == from) {
    undefine STATS_*
    stats windows using (averagedCentre(5)):5 nooutput
    if (exists("STATS_records") && STATS_records >= 3) { keN = STATS_records; keA = STATS_intercept; keB = STATS_slope; keT0 = STATS_min_x; keT1 = STATS_max_x; keM = STATS_mean_y }
}
if (from == from && strlen(boundary) > 0) {
    undefine STATS_*
    stats windows using (averagedCentre(10)):10 nooutput
    if (exists("STATS_records") && STATS_records >= 3) { boundaryN = STATS_records; boundaryA = STATS_intercept; boundaryB = STATS_slope; boundaryT0 = STATS_min_x; boundaryT1 = STATS_max_x }
}
keLine(t) = (keN > 0 && t >= keT0 && t <= keT1) ? keA + keB * t : NaN
boundaryLine(t) = (boundaryN > 0 && t >= boundaryT0 && t <= boundaryT1) ? boundaryA + boundaryB * t : NaN
keLineTitle = keN > 0 ? sprintf("line through the %d windows averaged: %+.1f %%", keN, 100 * keB * (keT1 - keT0) / abs(keM)) : ""
boundaryLineTitle = boundaryN > 0 ? sprintf("line through the %d windows averaged: %+.2f <d>", boundaryN, boundaryB * (boundaryT1 - boundaryT0)) : ""
set samples 1000
# Window means as horizontal steps: from start (2) to end (3) at the mean.
if (strlen(boundary) > 0) { set multiplot layout 2, 1 }
set title "Kinetic energy and its window means"
set xlabel "time t [s]"
set ylabel "<E> / (<m> g <d> / 2)"
set key top left box opaque
plot energy using 1:3 with lines linecolor rgb "gray60" title "energy.dat", \
     windows using 2:5:($3 - $2):(0) with vectors nohead linewidth 3 linecolor rgb "dark-blue" title "window mean", \
     windows using (0.5 * ($2 + $3)):5:6 with yerrorbars pointtype 7 pointsize 0.5 linecolor rgb "dark-blue" notitle, \
     keLine(x) with lines linewidth 2 dashtype 3 linecolor rgb "orange-red" title keLineTitle
if (strlen(boundary) > 0) {
    set title "Plug boundary and its window means"
    set ylabel "boundary height above the base / <d>"
    plot boundary using 1:6 with linespoints pointtype 6 linecolor rgb "gray50" title "boundary.dat", \
         windows using 2:10:($3 - $2):(0) with vectors nohead linewidth 3 linecolor rgb "dark-red" title "window mean", \
         boundaryLine(x) with lines linewidth 2 dashtype 3 linecolor rgb "orange-red" title boundaryLineTitle
    unset multiplot
}
set output
