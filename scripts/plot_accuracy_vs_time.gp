# SPDX-License-Identifier: MIT
# What accuracy costs in time: each run's error against the wall time of its stepping loop,
# log-log, one panel per case (each case has its own error measure), points grouped by the knob
# that was changed and numbered by the `run` column of the CSV (the table of
# docs/accuracy-vs-time.md), each case's Pareto front (no other run of the case is both faster
# and at least as accurate) drawn as a dashed staircase through ringed points. Written by
# scripts/accuracy-vs-time.sh; by hand, from the repository root:
#   /usr/bin/python3 scripts/accuracy_figure_data.py docs/data/accuracy_vs_time.csv \
#     out/accuracy-vs-time
#   gnuplot -e "csv='docs/data/accuracy_vs_time.csv'" -e "figure_data='out/accuracy-vs-time'" \
#     -e "output='docs/figures/accuracy_vs_time.png'" scripts/plot_accuracy_vs_time.gp
# figure_data holds pareto.dat and labels.dat (accuracy_figure_data.py), one block per panel in
# panel order: the Pareto fronts, and where each run's number goes (close points get a column of
# labels, with a thin line to each moved one).
# CSV columns: 1 run, 2 case, 3 knob, 4 setting, 7 wall_s, 8 error, 11 pareto.
if (!exists("csv")) csv = 'docs/data/accuracy_vs_time.csv'
if (!exists("figure_data")) figure_data = 'out/accuracy-vs-time'
pareto = figure_data.'/pareto.dat'
labels = figure_data.'/labels.dat'
if (!exists("output")) output = 'docs/figures/accuracy_vs_time.png'

set datafile separator ","
set terminal pngcairo size 1400,1100 font 'sans,10' noenhanced
set output output
set logscale xy
set grid
set format x '%g'
set format y '%g'
set xlabel 'wall time of the stepping loop [s] (one thread)'
set key below horizontal font ',9' width 1

# x (wall_s) of the rows of case C whose knob is K, else undefined; errors of 0 are skipped.
sel(C, K) = (strcol(2) eq C && strcol(3) eq K && $8 > 0) ? $7 : NaN
# The same by a word in the setting (the bed's two models).
sel_setting(C, W) = (strcol(2) eq C && strstrt(strcol(4), W) > 0 && $8 > 0) ? $7 : NaN
on_front(C) = (strcol(2) eq C && $11 == 1) ? $7 : NaN
# A leader line from a point to its label where the label was moved up or down.
moved(dx) = abs(log10($4 / $2)) > 0.02 ? dx : NaN
front = 'with steps lw 1.5 dt 2 lc rgb "black" title "Pareto front"'
ring = 'with points pt 6 ps 2.6 lc rgb "black" notitle'
lab = 'with labels left font ",8" offset char 1.2,0 tc rgb "#333333" notitle'
leader = 'with vectors nohead lw 0.6 lc rgb "#999999" notitle'

set multiplot layout 2,2 title 'What accuracy costs in time (scripts/accuracy-vs-time.sh; numbers: run, see docs/accuracy-vs-time.md)'

set title 'Poiseuille start-up, t = 0.2 s'
set ylabel 'relative L2 error of v_x'
plot pareto index 0 using 1:2 @front, \
     csv skip 1 using (on_front('poiseuille')):8 @ring, \
     csv skip 1 using (sel('poiseuille', 'baseline')):8 with points pt 5 ps 1.6 lc rgb '#000000' title 'baseline (quintic, 20 across)', \
     csv skip 1 using (sel('poiseuille', 'resolution')):8 with points pt 7 ps 1.4 lc rgb '#b2182b' title 'resolution', \
     csv skip 1 using (sel('poiseuille', 'kernel')):8 with points pt 9 ps 1.6 lc rgb '#2166ac' title 'kernel', \
     csv skip 1 using (sel('poiseuille', 'precision')):8 with points pt 11 ps 1.6 lc rgb '#1b7837' title 'precision', \
     csv skip 1 using (sel('poiseuille', 'integrator')):8 with points pt 13 ps 1.6 lc rgb '#762a83' title 'integrator', \
     csv skip 1 using (sel('poiseuille', 'viscous_stage')):8 with points pt 15 ps 1.6 lc rgb '#e08214' title 'viscous stage', \
     labels index 0 using 1:2:(moved($3 - $1)):($4 - $2) @leader, \
     labels index 0 using 3:4:5 @lab

set title 'Bingham Poiseuille, steady state (t = 0.6 s), 10 across'
set ylabel 'relative L2 error of v_x'
plot pareto index 1 using 1:2 @front, \
     csv skip 1 using (on_front('bingham_poiseuille')):8 @ring, \
     csv skip 1 using (sel('bingham_poiseuille', 'eta_max explicit')):8 with points pt 7 ps 1.4 lc rgb '#b2182b' title 'eta_max 5, 15, 50 mu_p, explicit', \
     csv skip 1 using (sel('bingham_poiseuille', 'eta_max implicit')):8 with points pt 9 ps 1.6 lc rgb '#2166ac' title 'eta_max 5, 15, 50 mu_p, implicit', \
     labels index 1 using 1:2:(moved($3 - $1)):($4 - $2) @leader, \
     labels index 1 using 3:4:5 @lab

set title 'Saturated bed at rest, dx = 1 cm, 1 s'
set ylabel 'max layer error of P_eff vs Terzaghi / bottom value'
plot pareto index 2 using 1:2 @front, \
     csv skip 1 using (on_front('bed_at_rest')):8 @ring, \
     csv skip 1 using (sel_setting('bed_at_rest', 'Terzaghi')):8 with points pt 7 ps 1.4 lc rgb '#b2182b' title 'TerzaghiColumn, c0 = 10 and 20 sqrt(gH)', \
     csv skip 1 using (sel_setting('bed_at_rest', 'Fourtakas')):8 with points pt 9 ps 1.6 lc rgb '#2166ac' title 'FourtakasRogers (its own formula differs)', \
     labels index 2 using 1:2:(moved($3 - $1)):($4 - $2) @leader, \
     labels index 2 using 3:4:5 @lab

set title 'Granular collapse, runout at t = 0.6 s'
set ylabel '|runout - runout(l0/50)| / runout(l0/50)'
plot pareto index 3 using 1:2 @front, \
     csv skip 1 using (on_front('granular_collapse')):8 @ring, \
     csv skip 1 using (sel('granular_collapse', 'resolution')):8 with points pt 5 ps 1.6 lc rgb '#000000' title 'l0/25, implicit (default)', \
     csv skip 1 using (sel('granular_collapse', 'eta_max explicit')):8 with points pt 7 ps 1.4 lc rgb '#b2182b' title 'eta_max, explicit', \
     csv skip 1 using (sel('granular_collapse', 'eta_max implicit')):8 with points pt 9 ps 1.6 lc rgb '#2166ac' title 'eta_max, implicit', \
     csv skip 1 using (sel('granular_collapse', 'viscous_tolerance')):8 with points pt 13 ps 1.6 lc rgb '#762a83' title 'CG tolerance', \
     labels index 3 using 1:2:(moved($3 - $1)):($4 - $2) @leader, \
     labels index 3 using 3:4:5 @lab

unset multiplot
