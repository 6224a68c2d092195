# Speed against accuracy: mean time per operation over the sweep against
# the failure rate over all scales, one point per kernel and n (labelled by
# n), one panel per test. Called by scripts/charts.sh with dir and out.
set terminal svg size 1200,800 dynamic font "sans,11" background "white"
set output out
set multiplot layout 2,3 title "Speed against accuracy over the degeneracy sweep 2^-1..2^-60 (labels: n)"
set xlabel "time per operation (ns)"
set ylabel "failures (%)"
set logscale x
set grid
set key top right font ",9"
set offsets 0, 0, 2, 2
tests = "side stabs classify chain10 chain30 nonmin30"
labels = "'side sign' 'stabs' 'minimal-polytope class' 'split (chains of 10)' 'split (chains of 30)' 'split, non-minimal start (chains of 30)'"
kernels = "double mpfr106 mpfr212 filtered exact"
do for [t=1:6] {
  set title word(labels, t)
  plot for [k=1:5] sprintf("%s/speed-%s-%s.dat", dir, word(tests, t), word(kernels, k)) using 1:2 with points pt 7 ps 1 lc k title word(kernels, k), \
       for [k=1:5] sprintf("%s/speed-%s-%s.dat", dir, word(tests, t), word(kernels, k)) using 1:2:3 with labels offset 0.8,0.5 font ",8" tc lt k notitle
}
unset multiplot
