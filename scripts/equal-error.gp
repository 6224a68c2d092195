# CPU time against RMSE per scene (docs/shadows.md, "Equal error"): the
# stratified-sampling curve over N = 16 .. 16384 and the exact image as two
# points, its render alone (open) and with the precomputation (filled);
# the first scene's points are labelled with N.
# Data: docs/shadows-equal-error.dat, one block per scene, columns
#   scene  kind  spp  CPU seconds  RMSE
# (written by scripts/equal-error.sh). Run from the repository root.
set terminal svg size 720,460 font "sans,12"
set output "docs/shadows-equal-error.svg"
set datafile separator "\t"
set logscale xy
set xlabel "CPU seconds (all threads)"
set ylabel "RMSE against the 4096-spp reference"
set grid
set key top right
stats "docs/shadows-equal-error.dat" using 0 nooutput
blocks = STATS_blocks
scene(b) = system(sprintf("awk -F'\\t' 'BEGIN{b=0} /^$/{if (p) b++; p=0; next} {p=1; if (b == %d) {print $1; exit}}' docs/shadows-equal-error.dat", b))
plot for [b=0:blocks-1] "docs/shadows-equal-error.dat" index b using ((strcol(2) eq "sampled") ? $4 : 1/0):5 \
       with linespoints pt 7 lc b+1 title scene(b)." sampling, N = 16 .. 16384", \
     "" index 0 using ((strcol(2) eq "sampled") ? $4 : 1/0):5:(sprintf("%d", $3)) \
       with labels offset 0,0.8 font ",9" tc lt 1 notitle, \
     for [b=0:blocks-1] "" index b using ((strcol(2) eq "exact-render") ? $4 : 1/0):5 \
       with points pt 4 ps 1.6 lc b+1 title scene(b)." exact, render", \
     for [b=0:blocks-1] "" index b using ((strcol(2) eq "exact-total") ? $4 : 1/0):5 \
       with points pt 5 ps 1.6 lc b+1 title scene(b)." exact, render + precomputation"
