# The flow-level dt study (etc/benchmark/flowConvergence): each time average with its
# block-averaged standard error against dt. Variables: datafile, outfile, plotdir.
# Columns: factor dt wallPerSimulated vs vsErr solidFraction solidFractionErr normalizedKE
# normalizedKEErr contacts contactsErr bridges bridgesErr.
width = 1200; height = 700
load plotdir."/pngTerminal.gp"
set output outfile
set multiplot layout 2, 3 title "the flow run on at dt0/f for the same time: means and standard errors (of the blocks, or of the realizations where larger)"
set logscale x
set grid
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
set xlabel "f (dt = dt0 / f)"
set xtics ("1" 1, "2" 2, "4" 4, "8" 8, "16" 16)
set xrange [0.7:*]
unset key
set ylabel "v_s / sqrt(g <d>)"
plot datafile using 1:4:5 with yerrorlines pointtype 7
set ylabel "solid-like fraction of H"
plot datafile using 1:6:7 with yerrorlines pointtype 7
set ylabel "KE*"
plot datafile using 1:8:9 with yerrorlines pointtype 7
set ylabel "contacts"
plot datafile using 1:10:11 with yerrorlines pointtype 7
set ylabel "bridges"
plot datafile using 1:12:13 with yerrorlines pointtype 7
set logscale y
set ylabel "wall s per simulated s"
plot datafile using 1:3 with linespoints pointtype 7
unset multiplot
