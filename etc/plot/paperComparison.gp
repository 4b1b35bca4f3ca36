# Our results against the paper's across inclinations (tutorials/wetInclinedPlane/compareWithPaper).
#   gnuplot -c paperComparison.gp TABLE OUTDIR
# TABLE: paperComparison.dat (columns inclination surfaceVelocity surfaceVelocityErr
# paperSurfaceVelocity solidFraction solidFractionErr paperSolidFraction strongestTangential
# strongestTangentialFrameMean strongestTangentialFrameErr paperStrongestTangential ...);
# OUTDIR gets paperComparison.png: the free-surface velocity, the solid-like fraction and the
# strongest tangential force against the angle, ours with error bars, the paper's as open squares.
if (ARGC < 2) { print "usage: gnuplot -c paperComparison.gp TABLE OUTDIR"; exit status 2 }
table = ARG1
outdir = ARG2
dir = system("dirname '".ARG0."'")

width = 1500; height = 500
load dir."/pngTerminal.gp"
set output outdir."/paperComparison.png"
set multiplot layout 1, 3
set grid
set xlabel "inclination alpha [deg]"
set xrange [22:28]
set key top left box opaque
ours = "linecolor rgb 'dark-blue' pointtype 7"
theirs = "linecolor rgb 'dark-red' pointtype 4 pointsize 1.5"

set title "Free-surface velocity"
set ylabel "v_s / sqrt(g <d>)"
plot table using 1:2:3 with yerrorbars @ours title "this toolkit", \
     "" using 1:4 with linespoints @theirs title "paper"

set title "Solid-like layer"
set ylabel "solid-like thickness / flow height"
set yrange [0:1]
plot table using 1:5:6 with yerrorbars @ours title "this toolkit", \
     "" using 1:7 with linespoints @theirs title "paper"
set yrange [*:*]

set title "Strongest tangential force"
set ylabel "f_t / <m> g"
set logscale y
plot table using 1:8 with points linecolor rgb "dark-blue" pointtype 5 title "this toolkit, all frames", \
     "" using 1:9:10 with yerrorbars @ours title "this toolkit, per frame", \
     "" using 1:11 with linespoints @theirs title "paper"
unset multiplot
set output
