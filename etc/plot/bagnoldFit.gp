# The Bagnold fit of layerProfile -bagnold (docs/physics.md 4.7): the velocity profile and both fits.
#   gnuplot -c bagnoldFit.gp PROFILE CURVES OUTDIR [TITLE [errors]]
# PROFILE: layerProfile's profile.dat (columns z zByD phi vx vxNorm ...); CURVES: its
# bagnoldFit.dat (columns zByD fixedExponent freeExponent, over the fitted range); OUTDIR gets
# bagnoldFit.png. "errors": PROFILE is an -average table, whose standard errors are drawn.
if (ARGC < 3) { print "usage: gnuplot -c bagnoldFit.gp PROFILE CURVES OUTDIR [TITLE [errors]]"; exit status 2 }
profile = ARG1
curves = ARG2
outdir = ARG3
title = (ARGC >= 4) ? ARG4 : ""
errors = (ARGC >= 5 && ARG5 eq "errors")
dir = system("dirname '".ARG0."'")

width = 640; height = 720
load dir."/pngTerminal.gp"
set output outdir."/bagnoldFit.png"
set grid
set key top left box opaque
set title "Bagnold fit, ".title
set xlabel "v_x / sqrt(g <d>)"
set ylabel "height above the base z / <d>"
set yrange [0:*]
if (errors) {
    plot profile using 5:2:11 with xerrorbars pointtype 7 linecolor rgb "black" title "profile", \
         curves using 2:1 with lines linewidth 2 linecolor rgb "dark-red" title "A [H^{3/2} - (H - z)^{3/2}]", \
         curves using 3:1 with lines dashtype 2 linewidth 2 linecolor rgb "dark-blue" title "v_s - C (H - z)^n"
} else {
    plot profile using 5:2 with points pointtype 7 linecolor rgb "black" title "profile", \
         curves using 2:1 with lines linewidth 2 linecolor rgb "dark-red" title "A [H^{3/2} - (H - z)^{3/2}]", \
         curves using 3:1 with lines dashtype 2 linewidth 2 linecolor rgb "dark-blue" title "v_s - C (H - z)^n"
}
