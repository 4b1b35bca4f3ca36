# The roofline of etc/benchmark/roofline: attainable flop/s of one core against flops per byte,
# under each build's multiply-add peak and the L2 and memory bandwidths, with the pair loop's
# points (one per build and law). Variables: datafile (columns: build law flops/byte achieved
# peak L2 memory), names (each row's "build-law", in order), outfile, plotdir.
width = 900; height = 600
load plotdir."/pngTerminal.gp"
set output outfile
set logscale xy
set grid
set key bottom right
set xrange [0.03:30]
set yrange [1e8:3e11]
set xlabel "flops per byte (of the caches, per contact)"
set ylabel "flop/s, one core"
set title "the pair loop against the host's roofline"
stats datafile using 5 nooutput name "peak"
stats datafile using 6 nooutput name "l2"
stats datafile using 7 nooutput name "mem"
roof(x, p, b) = (x * b < p ? x * b : p)
n = words(names)
plot roof(x, peak_max, l2_max) with lines lw 2 title sprintf("L2 %.3g B/s, peak %.3g flop/s", l2_max, peak_max), \
     (peak_min < peak_max ? roof(x, peak_min, l2_max) : 1/0) with lines lw 1 title sprintf("peak of the narrower lanes %.3g flop/s", peak_min), \
     roof(x, peak_max, mem_max) with lines lw 2 dt 2 title sprintf("memory %.3g B/s", mem_max), \
     for [i = 1:n] datafile every ::(i - 1)::(i - 1) using 3:4 with points pt (4 + i) ps 1.8 title word(names, i)
