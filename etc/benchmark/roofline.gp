# The roofline of etc/benchmark/roofline: attainable flop/s of one core against flops per byte,
# under the multiply-add peak and the L2 and memory bandwidths of each build's lanes, with the
# pair loop's dry and wet points. Variables: datafile (columns: build law flops/byte achieved
# peak L2 memory), outfile, plotdir.
width = 900; height = 600
load plotdir."/pngTerminal.gp"
set output outfile
set logscale xy
set grid
set key bottom right
set xrange [0.03:30]
set yrange [1e8:2e11]
set xlabel "flops per byte (of the caches, per contact)"
set ylabel "flop/s, one core"
set title "the pair loop against the host's roofline"
stats datafile using 5 nooutput name "peak"
stats datafile using 6 nooutput name "l2"
stats datafile using 7 nooutput name "mem"
roof(x, p, b) = (x * b < p ? x * b : p)
plot roof(x, peak_max, l2_max) with lines lw 2 title sprintf("peak %.3g flop/s, L2 %.3g B/s", peak_max, l2_max), \
     roof(x, peak_min, mem_max) with lines lw 2 dt 2 title sprintf("memory %.3g B/s", mem_max), \
     datafile using 3:(strcol(2) eq "dry" ? $4 : 1/0):(sprintf("%s dry", strcol(1))) with labels point pt 7 ps 1.5 offset 0,1 notitle, \
     datafile using 3:(strcol(2) eq "wet" ? $4 : 1/0):(sprintf("%s wet", strcol(1))) with labels point pt 5 ps 1.5 offset 0,-1 notitle
