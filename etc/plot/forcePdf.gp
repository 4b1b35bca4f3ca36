# The force PDFs of forcePdf: normal forces (the paper's Fig. 6 a, b) and tangential forces
# (Fig. 7 a, b) in the solid-like and fluid-like regions.
#   gnuplot -c forcePdf.gp FOLDER [BINNING [TITLE]]
# FOLDER: a postProcessing/forcePdf/<time>/ with normalSolid.dat normalFluid.dat
# tangentialSolid.dat tangentialFluid.dat (columns f pdf count fLower fUpper, f in <m> g);
# BINNING: linear (default) or logarithmic, as in system/forcePdfDict. FOLDER gets
# normalPdf.png and tangentialPdf.png.
if (ARGC < 1) { print "usage: gnuplot -c forcePdf.gp FOLDER [BINNING [TITLE]]"; exit status 2 }
folder = ARG1
logBins = (ARGC >= 2 && ARG2 eq "logarithmic")
title = (ARGC >= 3) ? ARG3 : ""
dir = system("dirname '".ARG0."'")

# Bins with a positive pdf in a table (0 for a missing, header-only or all-zero one, an empty
# region): such panels say so instead of failing.
rows(file) = int(system("awk '!/^#/ && $2 > 0 {n++} END {print n+0}' '".file."' 2>/dev/null || echo 0"))
positive(x) = (x > 0) ? x : NaN
compressive(f, p) = (f > 0) ? positive(p) : NaN
tensile(f, p) = (f < 0) ? positive(p) : NaN

width = 1100; height = 520
load dir."/pngTerminal.gp"
set grid
set logscale y
set format y "10^{%T}"
set key top right box opaque

# ---- Normal forces ------------------------------------------------------------------------------
set output folder."/normalPdf.png"
set multiplot layout 1, 2 title "Normal forces ".title
do for [region in "Solid Fluid"] {
    file = folder."/normal".region.".dat"
    set title (region eq "Solid" ? "(a) solid-like" : "(b) fluid-like")
    set ylabel "pdf"
    set xlabel (logBins ? "|f_n| / <m> g" : "f_n / <m> g")
    if (rows(file) == 0) {
        note = "no contacts"
        load dir."/emptyPanel.gp"
    } else {
        if (logBins) {
            set logscale x
            set format x "10^{%T}"
            plot file using (abs($1)):(compressive($1, $2)) with linespoints pointtype 7 linecolor rgb "dark-blue" title "compressive f_n^+", \
                 file using (abs($1)):(tensile($1, $2)) with linespoints pointtype 6 linecolor rgb "dark-red" title "tensile f_n^-"
            unset logscale x
            set format x "% h"
        } else {
            plot file using 1:(compressive($1, $2)) with linespoints pointtype 7 linecolor rgb "dark-blue" title "compressive f_n^+", \
                 file using 1:(tensile($1, $2)) with linespoints pointtype 6 linecolor rgb "dark-red" title "tensile f_n^-"
        }
    }
}
unset multiplot

# ---- Tangential forces --------------------------------------------------------------------------
set output folder."/tangentialPdf.png"
set multiplot layout 1, 2 title "Tangential forces ".title
do for [region in "Solid Fluid"] {
    file = folder."/tangential".region.".dat"
    set title (region eq "Solid" ? "(a) solid-like" : "(b) fluid-like")
    set ylabel "pdf"
    set xlabel "f_t / <m> g"
    if (rows(file) == 0) {
        note = "no contacts"
        load dir."/emptyPanel.gp"
    } else {
        if (logBins) { set logscale x; set format x "10^{%T}" }
        plot file using 1:(positive($2)) with linespoints pointtype 7 linecolor rgb "dark-green" notitle
        if (logBins) { unset logscale x; set format x "% h" }
    }
}
unset multiplot
set output
