# The projected parallel efficiency (etc/benchmark/projectParallel): C N / (P T) against the
# number of ranks P, for the full-size sample and the sample of 1e6 grains.
#   gnuplot -c efficiency.gp PROJECTION.dat OUTDIR
# PROJECTION.dat: columns sample grains ranks own ghostsMax neighbours computeS exchangeS agreeS
# stepS efficiency studyHours. OUTDIR gets efficiency.png.
if (ARGC < 2) { print "usage: gnuplot -c efficiency.gp PROJECTION.dat OUTDIR"; exit status 2 }
table = ARG1
outdir = ARG2
dir = system("dirname '".ARG0."'")

width = 800; height = 560
load dir."/pngTerminal.gp"
set grid
set logscale x 2
set yrange [0:1.05]
set xlabel "ranks (subdomains n x n, one core each)"
set ylabel "parallel efficiency (projected from measurements)"
set key bottom left
set output outdir."/efficiency.png"
set title "wetFlowSolver -parallel, projected (pair loop and loopback messages measured on one host)"
plot table using (strcol(1) eq "fullSize" ? $3 : NaN):11 with linespoints pt 7 title "full size, 19,628 grains", \
     table using (strcol(1) eq "million" ? $3 : NaN):11 with linespoints pt 5 title "1e6 grains", \
     0.8 with lines dt 2 lc rgb "gray" title "80 %"
