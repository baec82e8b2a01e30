# SPDX-License-Identifier: MIT
# The four water-height gauges of the 3D dam break (examples/dam_break_3d, gauges.csv: t, H1_m,
# ..., H4_m) against the measured heights of Kleefsman et al. (2005), one panel per gauge, one
# curve per run, as one PNG.
#
# Usage (from the repository root):
#   gnuplot -e "files='out/a/gauges.csv out/b/gauges.csv'" -e "titles='dx\ 0.04 dx\ 0.0322'" \
#           -e "out='docs/figures/dam_break_3d_gauges.png'" \
#           [-e "measured='../shared/data/kleefsman2005/water_heights.tsv'"] [-e "xmax=6"] \
#           scripts/plot_gauges.gp
# titles: one word per file, a backslash-escaped space inside a title (as above).

if (!exists("files") || !exists("out")) {
  print "plot_gauges.gp: give -e \"files='a.csv b.csv'\" -e \"out='figure.png'\""
  exit status 2
}
if (!exists("titles")) titles = files
has_measured = exists("measured")
if (!exists("xmax")) xmax = 6

set datafile separator ",\t"
set terminal pngcairo size 1000,640 font ",10" noenhanced
set output out
set multiplot layout 2,2 title "3D dam break against a box (MARIN, Kleefsman et al. 2005): water height at the gauges"
set grid
set xrange [0:xmax]
set xlabel "t (s)"
set ylabel "water height (m)"
set key top right
names = "H1 H2 H3 H4"
title_of(k) = system(sprintf("echo '%s' | sed 's/\\\\ /~/g' | tr ' ' '\\n' | sed -n %dp | tr '~' ' '", titles, k))
do for [k = 1:4] {
  set title sprintf("%s (x = %s m)", word(names, k), word("0.496 0.992 1.488 2.638", k))
  if (has_measured) {
    plot measured using 1:(column(k + 1)) skip 1 with lines lw 2 lc rgb "black" title "measured", \
         for [i = 1:words(files)] word(files, i) using 1:(column(k + 1)) skip 1 with lines lw 1.5 \
           title title_of(i)
  } else {
    plot for [i = 1:words(files)] word(files, i) using 1:(column(k + 1)) skip 1 with lines \
           lw 1.5 title title_of(i)
  }
}
unset multiplot
