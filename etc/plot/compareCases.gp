# The figures of etc/plot/compareCases: the steady kinetic energy against the inclination (the
# paper's Fig. 3b), velocity and packing profiles (Fig. 5) and force PDFs (Figs. 6, 7) of
# several cases overlaid.
#   gnuplot -c compareCases.gp OUTDIR "PROFILE..." "ALPHA..." "FORCEDIR..." "ALPHA..."
# Space-separated lists: the profile.dat files and their inclinations, the forcePdf folders and
# theirs (either may be empty).
if (ARGC < 5) { print "usage: gnuplot -c compareCases.gp OUTDIR PROFILES ALPHAS FORCEDIRS ALPHAS"; exit status 2 }
outdir = ARG1
profiles = ARG2
profileLabels = ARG3
forces = ARG4
forceLabels = ARG5
dir = system("dirname '".ARG0."'")
positive(x) = (x > 0) ? x : NaN
compressive(f, p) = (f > 0) ? positive(p) : NaN
tensile(f, p) = (f < 0) ? positive(p) : NaN
filled(file) = int(system("awk '!/^#/ && $2 > 0 {n++} END {print n+0}' '".file."' 2>/dev/null || echo 0"))

width = 800; height = 560
load dir."/pngTerminal.gp"
set grid
set key top left box opaque

set output outdir."/keVsInclination.png"
set title "Steady normalised kinetic energy against the inclination"
set xlabel "inclination {/Symbol a} [deg]"
set ylabel "<E> / (<m> g <d> / 2)"
set logscale y
plot outdir."/keVsInclination.dat" using 1:(positive($2)) with linespoints pointtype 7 linecolor rgb "dark-blue" notitle
unset logscale y

if (words(profiles) > 0) {
    set output outdir."/velocityProfiles.png"
    set title "Velocity profiles"
    set xlabel "v_x / sqrt(g <d>)"
    set ylabel "height above the base z / <d>"
    set yrange [0:*]
    plot for [i=1:words(profiles)] word(profiles, i) using 5:2 with linespoints pointtype 6+i \
         title "{/Symbol a} = ".word(profileLabels, i)
    set output outdir."/packingProfiles.png"
    set title "Packing fraction"
    set xlabel "packing fraction {/Symbol F}"
    set xrange [0:0.8]
    plot for [i=1:words(profiles)] word(profiles, i) using 3:2 with linespoints pointtype 6+i \
         title "{/Symbol a} = ".word(profileLabels, i)
    unset xrange
    set xrange [*:*]
    set yrange [*:*]
}

if (words(forces) > 0) {
    width = 1100; height = 520
    load dir."/pngTerminal.gp"
    set logscale y
    set format y "10^{%T}"
    set key top right box opaque
    do for [kind in "normal tangential"] {
        set output outdir."/".kind."Pdf.png"
        set multiplot layout 1, 2 title (kind eq "normal" ? "Normal forces" : "Tangential forces")
        do for [region in "Solid Fluid"] {
            set title (region eq "Solid" ? "(a) solid-like" : "(b) fluid-like")
            set xlabel (kind eq "normal" ? "f_n / <m> g" : "f_t / <m> g")
            set ylabel "pdf"
            any = 0
            do for [i=1:words(forces)] { any = any + filled(word(forces, i)."/".kind.region.".dat") }
            if (any == 0) {
                note = "no contacts"
                load dir."/emptyPanel.gp"
            } else {
                plot for [i=1:words(forces)] word(forces, i)."/".kind.region.".dat" \
                     using 1:(positive($2)) with linespoints pointtype 6+i title "{/Symbol a} = ".word(forceLabels, i)
            }
        }
        unset multiplot
    }
}
set output
