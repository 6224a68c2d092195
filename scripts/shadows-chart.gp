# Render time against RMSE on the default scene (docs/shadows.md): the
# stratified-sampling curve over N = 16..4096 and the exact method as one
# point. Data: docs/shadows-time-rmse.dat, columns
#   label  CPU seconds  wall seconds  RMSE
# (written from results.json by scripts/shadows-chart.sh).
# Run: gnuplot scripts/shadows-chart.gp  (from the repository root)
set terminal svg size 640,420 font "sans,12"
set output "docs/shadows-time-rmse.svg"
set logscale xy
set xlabel "render CPU time [s] (primary rays + shading, all threads)"
set ylabel "RMSE against the 4096-spp reference"
set grid
set key top right
plot "< grep -v '^exact' docs/shadows-time-rmse.dat" using 2:4 with linespoints pt 7 title "stratified sampling, N = 16 .. 4096", \
     "" using 2:4:1 with labels offset 2.2,0.6 notitle, \
     "< grep '^exact' docs/shadows-time-rmse.dat" using 2:4 with points pt 5 ps 1.5 title "exact (from-point queries)"
