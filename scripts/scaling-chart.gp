# The exact method's precomputation against polygon count and light size
# (docs/shadows.md, "Scaling"). Data: docs/shadows-scaling.dat, a copy of
# out/scaling/runs.tsv (scripts/scaling.sh), columns
#   name  triangles  light side  precompute wall [s]  build thread-s  inner nodes  pairs built  peak [MiB]
# The polygon count adds the ground's 256 tiles. Run from the repository root.
set terminal svg size 900,640 font "sans,11"
set output "docs/shadows-scaling.svg"
set datafile separator "\t"
set multiplot layout 2,2
set grid
set logscale xy
set xrange [1000:150000]
set xlabel "polygons (bunny decimated; 100k: a Loop step; + 256 tiles)"
poly(t) = t + 256
# The polygon series is the runs with the scene's own light (side 0.8).
mesh(n) = ($3 == 0.8) ? n : 1/0
set ylabel "seconds (2 threads)"
set key top left
plot "docs/shadows-scaling.dat" using (mesh(poly($2))):4 with linespoints pt 7 title "precomputation, wall", \
     "" using (mesh(poly($2))):5 with linespoints pt 6 title "build thread-seconds", \
     "" using (mesh(poly($2))):(poly($2) / 1000) with lines dt 2 title "10 s per 10,000 polygons"
set ylabel "BSP inner nodes per polygon"
unset logscale y
set yrange [0:*]
plot "docs/shadows-scaling.dat" using (mesh(poly($2))):($6 / poly($2)) with linespoints pt 7 title "inner nodes / polygon", \
     10 with lines dt 2 title "10 per polygon"
set logscale y
set autoscale y
set ylabel "peak resident memory [MiB]"
plot "docs/shadows-scaling.dat" using (mesh(poly($2))):8 with linespoints pt 7 title "peak memory", \
     4096 with lines dt 2 title "4 GiB"
unset logscale x
set autoscale x
set logscale x 2
set xlabel "light side (square light, 10,254 polygons)"
set ylabel "precomputation wall [s] / inner nodes per polygon"
# The light series is the runs of the 10k mesh.
lights = "< awk -F'\t' '$2 == 9998' docs/shadows-scaling.dat | sort -t'\t' -k3 -g"
plot lights using 3:4 with linespoints pt 7 title "precomputation, wall [s]", \
     lights using 3:($6 / poly($2)) with linespoints pt 5 title "inner nodes / polygon"
unset multiplot
