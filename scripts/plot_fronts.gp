# SPDX-License-Identifier: MIT
# Front position against time from the examples' front.csv files (columns t,front_m), one
# curve per file, optionally with a reference curve or level, as one PNG.
#
# Usage (from the repository root):
#   gnuplot -e "files='out/a/front.csv out/b/front.csv'" -e "titles='run\ a run\ b'" \
#           -e "out='docs/figures/front.png'" [-e "ylabel='front (m)'"] \
#           [-e "reference='3 + 2*sqrt(9.81*0.35)*x'" -e "reference_title='Ritter (1892)'"] \
#           [-e "xmax=1.1"] scripts/plot_fronts.gp
# titles: one word per file, a backslash-escaped space inside a title (as above).

if (!exists("files") || !exists("out")) {
  print "plot_fronts.gp: give -e \"files='a.csv b.csv'\" -e \"out='figure.png'\""
  exit status 2
}
if (!exists("titles")) titles = files
if (!exists("ylabel")) ylabel = "front, m from the left wall"
has_reference = exists("reference")
if (!exists("reference_title")) reference_title = "reference"

set datafile separator ","
set terminal pngcairo size 800,420 font ",10"
set output out
set xlabel "t (s)"
set ylabel ylabel
set key top left
set grid
if (exists("xmax")) set xrange [0:xmax]
title_of(k) = system(sprintf("echo '%s' | sed 's/\\\\ /~/g' | tr ' ' '\\n' | sed -n %dp | tr '~' ' '", titles, k))
if (has_reference) {
  plot for [k = 1:words(files)] word(files, k) using 1:2 skip 1 with lines lw 2 title title_of(k), \
       @reference with lines dt 2 lc rgb "black" title reference_title
} else {
  plot for [k = 1:words(files)] word(files, k) using 1:2 skip 1 with lines lw 2 title title_of(k)
}
