# SPDX-License-Identifier: MIT
# Front position against time from the examples' front.csv files (columns t,front_m), one
# curve per file, optionally with a reference curve or level and measured points, as one PNG.
#
# Usage (from the repository root):
#   gnuplot -e "files='out/a/front.csv out/b/front.csv'" -e "titles='run\ a run\ b'" \
#           -e "out='docs/figures/front.png'" [-e "plot_title='Dam break: front'"] \
#           [-e "ylabel='front (m)'"] [-e "xlabel='t (s)'"] \
#           [-e "reference='3 + 2*sqrt(9.81*0.35)*x'" -e "reference_title='Ritter (1892)'"] \
#           [-e "measured='../shared/data/koshizuka_oka1996/front.tsv'" \
#            -e "measured_title='Koshizuka \& Oka (1996)'"] \
#           [-e "xscale=4.43" -e "yscale=1"] [-e "xmax=1.1"] scripts/plot_fronts.gp
# titles: one word per file, a backslash-escaped space inside a title (as above).
# measured: t and front a line after a header line, tab- or comma-separated, drawn as points.
# xscale, yscale multiply every t and front (the runs' and the measured ones), e.g. to the
# dimensionless T = t sqrt(2 g / L) and Z = front / L of Martin & Moyce (1952); a reference is
# a function of the scaled time.

if (!exists("files") || !exists("out")) {
  print "plot_fronts.gp: give -e \"files='a.csv b.csv'\" -e \"out='figure.png'\""
  exit status 2
}
if (!exists("titles")) titles = files
if (!exists("ylabel")) ylabel = "front, m from the left wall"
if (!exists("xlabel")) xlabel = "t (s)"
has_reference = exists("reference")
if (!exists("reference_title")) reference_title = "reference"
has_measured = exists("measured")
if (!exists("measured_title")) measured_title = "measured"
if (!exists("xscale")) xscale = 1.0
if (!exists("yscale")) yscale = 1.0

set datafile separator ",\t"
set terminal pngcairo size 800,420 font ",10" noenhanced
set output out
if (exists("plot_title")) set title plot_title
set xlabel xlabel
set ylabel ylabel
set key top left
set grid
if (exists("xmax")) set xrange [0:xmax]
title_of(k) = system(sprintf("echo '%s' | sed 's/\\\\ /~/g' | tr ' ' '\\n' | sed -n %dp | tr '~' ' '", titles, k))
runs = 'for [k = 1:words(files)] word(files, k) using ($1*xscale):($2*yscale) skip 1 with lines lw 2 title title_of(k)'
reference_curve = has_reference ? reference.' with lines dt 2 lc rgb "black" title reference_title' : ''
measured_points = 'measured using ($1*xscale):($2*yscale) skip 1 with points pt 7 ps 1 lc rgb "black" title measured_title'
if (has_reference && has_measured) {
  plot @runs, @reference_curve, @measured_points
} else {
  if (has_reference) {
    plot @runs, @reference_curve
  } else {
    if (has_measured) {
      plot @runs, @measured_points
    } else {
      plot @runs
    }
  }
}
