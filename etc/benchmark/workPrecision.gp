# Error against cost for the work-precision study (etc/benchmark/workPrecision).
# Variables: datafile, outfile, plotdir. Index 0 of the table: predicted dashpot velocity, 1: lagged.
width = 1100; height = 450
load plotdir."/pngTerminal.gp"
set output outfile
set multiplot layout 1, 2
set logscale xy
set grid
set key bottom left
set xlabel "steps per small-small collision"
set ylabel "error in e (40 onset phases)"
set title "binary collisions (dt0/1, /2, /4, /8)"
plot datafile index 0 using 10:4 with linespoints title "ss mean |e - e_{exact}|, predicted", \
     datafile index 1 using 10:4 with linespoints title "ss mean |e - e_{exact}|, lagged", \
     datafile index 0 using 10:(abs($13)) with linespoints title "ss |mean bias|, predicted", \
     datafile index 1 using 10:(abs($13)) with linespoints title "ss |mean bias|, lagged"
set xlabel "wall seconds per simulated second"
set ylabel "relative error of the mean KE (against dt0/16)"
set title "small wet chute"
plot datafile index 0 using 12:11 with linespoints title "predicted", \
     datafile index 1 using 12:11 with linespoints title "lagged"
unset multiplot
