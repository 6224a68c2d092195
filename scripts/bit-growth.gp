# Bit length of Exact's vertices along split chains (one curve per n) and
# the Hadamard bound from the inputs' bit lengths (dashed). Called by
# scripts/charts.sh with dat (the data file) and out (the SVG).
set terminal svg size 800,500 dynamic font "sans,12" background "white"
set output out
set title "Exact vertex coordinates along chains of random splits (primitive integer vectors)"
set xlabel "splits in the chain"
set ylabel "bits (largest coordinate, over all vertices and chains)"
set key outside right top
set grid
set logscale y 2
set yrange [8:*]
plot for [i=0:3] dat index i using 1:2 with linespoints lw 2 pt 7 ps 0.5 lc i+1 title sprintf("n = %d", i+2), \
     for [i=0:3] dat index i using 1:3 with lines dt 2 lc i+1 title sprintf("bound, n = %d", i+2)
