# Failure rate against degeneracy scale 2^-k, one curve per kernel, one
# panel per test (all n together). Called by scripts/charts.sh with dir
# (the data files fail-<test>.dat) and out (the SVG).
set terminal svg size 1200,800 dynamic font "sans,11" background "white"
set output out
set multiplot layout 2,3 title "Wrong answers against Exact, by degeneracy scale (n = 2..5 together)"
set xlabel "degeneracy scale: k in 2^-k"
set ylabel "failures (%)"
set grid
set key top left font ",9"
set yrange [0:*]
titles = "side stabs classify chain10 chain30 nonmin30"
labels = "'side sign' 'stabs' 'minimal-polytope class' 'split chains of 10 (invalid)' 'split chains of 30 (invalid)' 'non-minimal start, chains of 30 (invalid)'"
do for [t=1:6] {
  set title word(labels, t)
  plot for [c=2:6] sprintf("%s/fail-%s.dat", dir, word(titles, t)) using 1:c with linespoints lw 2 pt c ps 0.6 title columnhead
}
unset multiplot
