# The ghosts a decomposition of the chute would exchange (benchmarks/GhostCounts.cpp): the largest
# ghost count of a subdomain over its own grains, against the number of subdomains, for the
# full-size sample and the sample of 1e6 grains.
#   gnuplot -c ghosts.gp GHOSTS.dat OUTDIR
# GHOSTS.dat: columns sample grains subdomains n widthByD reachByD grainsPerSubdomain ghostsMean
# ghostsMax ghostFractionMax sourcesMax seconds. OUTDIR gets ghosts.png.
if (ARGC < 2) { print "usage: gnuplot -c ghosts.gp GHOSTS.dat OUTDIR"; exit status 2 }
table = ARG1
outdir = ARG2
dir = system("dirname '".ARG0."'")

width = 800; height = 560
load dir."/pngTerminal.gp"
set grid
set logscale xy 2
set xlabel "subdomains (n x n)"
set ylabel "ghosts / own grains (the largest over the subdomains)"
set key top left
set output outdir."/ghosts.png"
set title "Ghost grains of a decomposition (reach 2 R_{max} + d_{rupt} + skin = 1.67 <d>)"
plot table using (strcol(1) eq "fullSize" ? $3 : NaN):10 with linespoints pt 7 title "full size, 19,628 grains (27 <d> square)", \
     table using (strcol(1) eq "million" ? $3 : NaN):10 with linespoints pt 5 title "1e6 grains (193 <d> square)"
