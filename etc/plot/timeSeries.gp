# The time series of layerProfile -timeSeries: the normalised kinetic energy against time (the
# paper's Fig. 3a) and the solid-like layer against time.
#   gnuplot -c timeSeries.gp BOUNDARY KINETIC OUTDIR
# BOUNDARY: boundary.dat (columns time baseZ surfaceZ flowHeight boundaryZ boundaryHeightByD
# solidFraction surfaceVelocityNorm normalizedKE flowHeightByD); KINETIC: kineticEnergy.dat (columns time
# normalizedKE kineticEnergy), or "" to use the time folders' own normalizedKE. OUTDIR gets
# kineticEnergy.png and boundary.png.
if (ARGC < 3) { print "usage: gnuplot -c timeSeries.gp BOUNDARY KINETIC OUTDIR"; exit status 2 }
boundary = ARG1
kinetic = ARG2
outdir = ARG3
dir = system("dirname '".ARG0."'")

width = 800; height = 560
load dir."/pngTerminal.gp"
set grid
set xlabel "time t [s]"

set output outdir."/kineticEnergy.png"
set title "Normalised kinetic energy"
set ylabel "<E> / (<m> g <d> / 2)"
set logscale y
set key bottom right box opaque
# A log axis cannot show zeros: they are left out.
positive(x) = (x > 0) ? x : NaN
if (strlen(kinetic) > 0) {
    plot kinetic using 1:(positive($2)) with lines linecolor rgb "dark-blue" title "energy.dat", \
         boundary using 1:(positive($9)) with points pointtype 7 linecolor rgb "dark-red" title "time folders"
} else {
    plot boundary using 1:(positive($9)) with linespoints pointtype 7 linecolor rgb "dark-red" title "time folders"
}
unset logscale y

set output outdir."/boundary.png"
set title "Solid-like / fluid-like boundary"
set ylabel "height above the base / <d>"
set y2label "solid-like fraction of the flow height"
set y2range [0:1.05]
set y2tics
set ytics nomirror
set yrange [0:*]
set key top right box opaque
plot boundary using 1:6 with linespoints pointtype 7 linecolor rgb "dark-blue" title "boundary", \
     boundary using 1:10 with lines dashtype 2 linecolor rgb "black" title "free surface", \
     boundary using 1:7 axes x1y2 with linespoints pointtype 6 linecolor rgb "dark-red" title "solidFraction"
set output
