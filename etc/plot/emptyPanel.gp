# An empty panel of a multiplot: a frame with a centred note and nothing else (no tics, no grid,
# no key: a logarithmic axis with no data would repeat its labels, and an empty opaque key box
# would draw as a stray line). Set `note` first; the settings of the other panels are put back:
#   note = "no contacts"; load dir."/emptyPanel.gp"
# Put back afterwards: logscale y, format y "10^{%T}", key top right box opaque, grid, tics.
set label 2 note at graph 0.5, graph 0.5 center
unset logscale y
unset key
unset grid
unset xtics
unset ytics
plot [0:1] [0:1] NaN notitle
unset label 2
set xtics
set ytics
set grid
set logscale y
set format y "10^{%T}"
set key top right box opaque
