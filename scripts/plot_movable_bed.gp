# SPDX-License-Identifier: MIT
# Bed and free-surface profiles of the movable-bed dam break (Spinewine 2005) of both
# effective-pressure models at the paper's four times, one PNG per time.
#
# Usage (from the repository root, after two runs of examples/movable_bed_dam_break):
#   gnuplot -e "terzaghi='out/mb_terzaghi/profiles.csv'" \
#           -e "fourtakas='out/mb_fourtakas/profiles.csv'" \
#           -e "outdir='docs/figures'" scripts/plot_movable_bed.gp
# Optional: -e "fine='out/mb_terzaghi_0.005/profiles.csv'" adds a finer Terzaghi run (dashed),
#           -e "label='dx = 0.01 m'" names the resolution of the two main runs.
# Writes <outdir>/movable_bed_t0.25.png ... movable_bed_t1.png; a time missing from a file
# leaves its curves out, and the finer run's legend entries with them (that run may stop at
# 0.5 s).

if (!exists("terzaghi") || !exists("fourtakas")) {
  print "plot_movable_bed.gp: give -e \"terzaghi='...'\" -e \"fourtakas='...'\""
  exit status 2
}
if (!exists("outdir")) outdir = "docs/figures"
if (!exists("label")) label = ""
has_fine = exists("fine")

set datafile separator ","
set datafile missing ""
set terminal pngcairo size 900,360 font ",10"
set xlabel "x (m) from the left wall; gate at x = 3 m"
set ylabel "elevation above the flume floor (m)"
set xrange [0:6]
set yrange [0:0.5]
set key top right
set grid

set style line 1 lw 2 lc rgb "#1f77b4"        # water, Terzaghi
set style line 2 lw 2 lc rgb "#8c564b"        # bed, Terzaghi
set style line 3 lw 1 lc rgb "#17becf"        # water, Fourtakas-Rogers
set style line 4 lw 1 lc rgb "#ff7f0e"        # bed, Fourtakas-Rogers
set style line 5 lw 1 dt 2 lc rgb "#1f77b4"   # water, finer Terzaghi run
set style line 6 lw 1 dt 2 lc rgb "#8c564b"   # bed, finer Terzaghi run

# Column col of the rows at time t (profiles.csv: t,x,free_surface,bed), NaN elsewhere.
at(col, t) = (abs($1 - t) < 1e-6) ? column(col) : NaN
# Whether profiles.csv `file` has rows at time t.
has_time(file, t) = int(system(sprintf("awk -F, -v t=%s 'NR > 1 && $1 - t < 1e-6 && t - $1 < 1e-6 {n++} END {print n + 0}' '%s'", t, file))) > 0

do for [t in "0.25 0.5 0.75 1"] {
  set output sprintf("%s/movable_bed_t%s.png", outdir, t)
  set title sprintf("Dam break on a movable bed at t = %s s%s", t, label eq "" ? "" : ", ".label)
  tt = real(t)
  if (has_fine && has_time(fine, t)) {
    plot terzaghi every ::1 using 2:(at(3, tt)) with lines ls 1 title "water, Terzaghi", \
         terzaghi every ::1 using 2:(at(4, tt)) with lines ls 2 title "bed, Terzaghi", \
         fourtakas every ::1 using 2:(at(3, tt)) with lines ls 3 title "water, Fourtakas-Rogers", \
         fourtakas every ::1 using 2:(at(4, tt)) with lines ls 4 title "bed, Fourtakas-Rogers", \
         fine every ::1 using 2:(at(3, tt)) with lines ls 5 title "water, Terzaghi, finer dx", \
         fine every ::1 using 2:(at(4, tt)) with lines ls 6 title "bed, Terzaghi, finer dx"
  } else {
    plot terzaghi every ::1 using 2:(at(3, tt)) with lines ls 1 title "water, Terzaghi", \
         terzaghi every ::1 using 2:(at(4, tt)) with lines ls 2 title "bed, Terzaghi", \
         fourtakas every ::1 using 2:(at(3, tt)) with lines ls 3 title "water, Fourtakas-Rogers", \
         fourtakas every ::1 using 2:(at(4, tt)) with lines ls 4 title "bed, Fourtakas-Rogers"
  }
  unset output
}
