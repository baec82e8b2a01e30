# SPDX-License-Identifier: MIT
# Submerged collapse with the dilatancy model (examples/submerged_collapse --pore-pressure darcy),
# loose and dense columns of Rondon, Pouliquen & Aussillous (2011): the deposit front and the
# excess pore pressure p_e at the base under the column against time, with the measured loose
# case. Reads each run's front.csv and pore_pressure.csv (darcy_excess_pa). Usage, from the
# repository root:
#   gnuplot -e "loose='out/loose'" -e "dense='out/dense'" \
#     [-e "data='../shared/data/rondon2011'"] [-e "figures='docs/figures'"] scripts/plot_dilatancy.gp
# writes <figures>/submerged_collapse_dilatancy.png.
if (!exists("data")) data = '../shared/data/rondon2011'
if (!exists("figures")) figures = 'docs/figures'
if (!exists("label")) label = ''
if (!exists("t_max")) t_max = 10.5  # s: the end of the time axes (the dense run ends at 10 s)

set datafile separator ",\t"
set terminal pngcairo size 1000,800 font 'sans,10'
set output figures.'/submerged_collapse_dilatancy.png'
set grid
set xrange [0:t_max]
cm = 100.0  # m -> cm
set multiplot layout 2,1 title 'Submerged collapse, dilatancy model (mu(J), Darcy p_e)'.label

set title 'front of the deposit'
set xlabel 't [s]'
set ylabel 'front from the left wall [cm]'
set yrange [0:25]
set key bottom right
plot loose.'/front.csv' skip 1 using 1:($2*cm) with lines lw 2 lc rgb '#b2182b' title 'model, loose (phi_0 = 0.55)', \
     dense.'/front.csv' skip 1 using 1:($2*cm) with lines lw 2 lc rgb '#2166ac' title 'model, dense (phi_0 = 0.60)', \
     data.'/loose_front.tsv' skip 1 using 1:2 with points pt 7 ps 1 lc rgb 'black' title 'experiment, loose'

set title 'excess pore pressure at the base under the column'
set ylabel 'p_e [Pa]'
set autoscale y
set key top right
plot loose.'/pore_pressure.csv' skip 1 using 1:6 with lines lw 1 lc rgb '#b2182b' title 'model, loose', \
     dense.'/pore_pressure.csv' skip 1 using 1:6 with lines lw 1 lc rgb '#2166ac' title 'model, dense', \
     data.'/loose_excess_pore_pressure.tsv' skip 1 using 1:2 with points pt 7 ps 1 lc rgb 'black' title 'experiment, loose', \
     0 with lines lc rgb 'gray' notitle
unset multiplot
