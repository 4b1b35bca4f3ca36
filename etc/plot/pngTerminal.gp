# The PNG terminal for the plotting scripts: pngcairo where gnuplot has it, else png (libgd).
# load "pngTerminal.gp" with width and height set, e.g. width = 800; height = 600.
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size width, height enhanced font ",11" linewidth 1.5
} else {
    set terminal png size width, height
}
