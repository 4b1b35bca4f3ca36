# The velocity and packing-fraction profiles of layerProfile (the paper's Fig. 5 a and b).
#   gnuplot -c layerProfile.gp PROFILE OUTDIR [BOUNDARY_BY_D [TITLE [errors]]]
# PROFILE: a profile.dat of layerProfile (columns z zByD phi vx vxNorm region ...); OUTDIR gets
# velocityProfile.png, packingProfile.png and profiles.png (both side by side). BOUNDARY_BY_D:
# the solid-like / fluid-like boundary above the base in <d>, drawn as a dashed line. "errors":
# the averaged table of -average, whose standard errors are drawn as bars.
if (ARGC < 2) { print "usage: gnuplot -c layerProfile.gp PROFILE OUTDIR [BOUNDARY_BY_D [TITLE [errors]]]"; exit status 2 }
profile = ARG1
outdir = ARG2
boundary = (ARGC >= 3 && strlen(ARG3) > 0) ? real(ARG3) : NaN
title = (ARGC >= 4) ? ARG4 : ""
errors = (ARGC >= 5 && ARG5 eq "errors")
dir = system("dirname '".ARG0."'")

width = 640; height = 720
load dir."/pngTerminal.gp"
set grid
set key top left box opaque
set ylabel "height above the base z / <d>"
set yrange [0:*]
if (boundary == boundary) {
    set arrow 1 from graph 0, first boundary to graph 1, first boundary nohead dashtype 2 linecolor rgb "gray40"
    set label 1 "solid-like above, fluid-like below" at graph 0.98, first boundary offset 0, 0.7 right textcolor rgb "gray40"
}

# Solid-like layers (column 6 = 1) filled, fluid-like open.
solid(r, x) = (r > 0.5) ? x : NaN
fluid(r, x) = (r > 0.5) ? NaN : x

set output outdir."/velocityProfile.png"
set title "Velocity profile ".title
set xlabel "v_x / sqrt(g <d>)"
if (errors) {
    plot profile using 5:2 with lines linecolor rgb "black" notitle, \
         "" using (solid($6, $5)):2:11 with xerrorbars pointtype 7 linecolor rgb "dark-blue" title "solid-like", \
         "" using (fluid($6, $5)):2:11 with xerrorbars pointtype 6 linecolor rgb "dark-red" title "fluid-like"
} else {
    plot profile using 5:2 with lines linecolor rgb "black" notitle, \
         "" using (solid($6, $5)):2 with points pointtype 7 linecolor rgb "dark-blue" title "solid-like", \
         "" using (fluid($6, $5)):2 with points pointtype 6 linecolor rgb "dark-red" title "fluid-like"
}

set output outdir."/packingProfile.png"
set title "Packing fraction ".title
unset key
if (boundary == boundary) { set label 1 left at graph 0.02, first boundary }
set xlabel "packing fraction {/Symbol F}"
set xrange [0:0.8]
if (errors) {
    plot profile using 3:2 with lines linecolor rgb "black" notitle, \
         "" using 3:2:9 with xerrorbars pointtype 7 linecolor rgb "dark-green" notitle
} else {
    plot profile using 3:2 with linespoints pointtype 7 linecolor rgb "dark-green" notitle
}
unset xrange
set xrange [*:*]

width = 1100; height = 640
load dir."/pngTerminal.gp"
set output outdir."/profiles.png"
set multiplot layout 1, 2 title title
set key top left box opaque
if (boundary == boundary) { set label 1 right at graph 0.98, first boundary }
set title "(a) velocity"
set xlabel "v_x / sqrt(g <d>)"
plot profile using 5:2 with lines linecolor rgb "black" notitle, \
     "" using (solid($6, $5)):2 with points pointtype 7 linecolor rgb "dark-blue" title "solid-like", \
     "" using (fluid($6, $5)):2 with points pointtype 6 linecolor rgb "dark-red" title "fluid-like"
set title "(b) packing fraction"
set xlabel "packing fraction {/Symbol F}"
set xrange [0:0.8]
unset key
if (boundary == boundary) { set label 1 left at graph 0.02, first boundary }
plot profile using 3:2 with linespoints pointtype 7 linecolor rgb "dark-green" notitle
unset multiplot
set output
