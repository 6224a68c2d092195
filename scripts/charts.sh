#!/bin/sh
# Charts of docs/ from their CSVs, rendered by gnuplot:
#   docs/bit-growth.svg          bits of exact vertices against chain length
#   docs/stability-failures.svg  failure rate against degeneracy scale
#   docs/stability-speed.svg     time per operation against failure rate
# With --run it first rebuilds and reruns the programs that write the CSVs,
# under nice, with sizes capped so that the whole regeneration takes a few
# minutes on the 2-core machine (measured in docs/benchmarks.md; the NVIS_*
# variables those programs read override the caps). NVIS_BUILD is the build
# directory, configured with -DNVIS_BUILD_BENCH=ON (default build/bench).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NVIS_BUILD:-$root/build/bench}
docs=$root/docs
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if [ "${1:-}" = "--run" ]; then
  nice cmake --build "$build" --target nvis-stability nvis-bit-growth -j"${JOBS:-2}"
  # n = 5 chains need a cap of 1000 vertices to run long: a split near a
  # vertex of a 14-polytope already gives parts of hundreds.
  NVIS_BIT_CHAINS=${NVIS_BIT_CHAINS:-3} NVIS_MAX_VERTICES=${NVIS_BIT_MAX_VERTICES:-1000} \
    nice "$build/bench/stability/nvis-bit-growth" "$docs/bit-growth.csv"
  NVIS_STAB_SCALES=${NVIS_STAB_SCALES:-1,8,16,24,32,40,44,48,52,56,60} NVIS_STAB_CASES=${NVIS_STAB_CASES:-200} \
    NVIS_STAB_CHAINS=${NVIS_STAB_CHAINS:-4} NVIS_MAX_VERTICES=${NVIS_MAX_VERTICES:-150} \
    nice "$build/bench/stability/nvis-stability" "$docs/stability.csv"
fi

# bit growth: per n and step, the largest bit length over the chains and
# the largest a-priori bound.
awk -F, 'NR > 1 {
  key = $1 " " $3
  if (!(key in bits) || $5 > bits[key]) bits[key] = $5
  if (!(key in bound) || $8 > bound[key]) bound[key] = $8
  if ($1 > maxn) maxn = $1
  if ($3 > maxs) maxs = $3
} END {
  for (n = 2; n <= maxn; ++n) {
    printf "# n=%d\n", n
    for (s = 1; s <= maxs; ++s) if ((n " " s) in bits) printf "%d %d %s\n", s, bits[n " " s], bound[n " " s]
    printf "\n\n"
  }
}' "$docs/bit-growth.csv" > "$tmp/bits.dat"
gnuplot -e "dat='$tmp/bits.dat'; out='$docs/bit-growth.svg'" "$root/scripts/bit-growth.gp"

if [ ! -f "$docs/stability.csv" ]; then
  echo "no $docs/stability.csv: run with --run first"
  exit 0
fi

# failure rate per test, kernel and scale, over all n: one block per test,
# columns k and one rate (%) per kernel.
kernels="double mpfr106 mpfr212 filtered exact"
tests="side stabs classify chain10 chain30 nonmin30"
for t in $tests; do
  awk -F, -v t="$t" -v kernels="$kernels" 'NR > 1 && $4 == t {
    cases[$3 "," $2] += $5; fail[$3 "," $2] += $6; ks[$3] = 1
  } END {
    nk = split(kernels, kn, " ")
    printf "k"; for (i = 1; i <= nk; ++i) printf " %s", kn[i]; printf "\n"
    n = 0; for (k in ks) order[++n] = k + 0
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) if (order[j] < order[i]) { x = order[i]; order[i] = order[j]; order[j] = x }
    for (i = 1; i <= n; ++i) {
      printf "%d", order[i]
      for (j = 1; j <= nk; ++j) { c = cases[order[i] "," kn[j]]; printf " %g", (c > 0 ? 100 * fail[order[i] "," kn[j]] / c : 0) }
      printf "\n"
    }
  }' "$docs/stability.csv" > "$tmp/fail-$t.dat"
done
gnuplot -e "dir='$tmp'; out='$docs/stability-failures.svg'" "$root/scripts/stability-failures.gp"

# speed against accuracy: per test, kernel and n, the mean time per
# operation over the sweep and the failure rate (%) over all scales.
for t in $tests; do
  for k in $kernels; do
    awk -F, -v t="$t" -v kern="$k" 'NR > 1 && $4 == t && $2 == kern {
      cases[$1] += $5; fail[$1] += $6; ns[$1] += $8; rows[$1] += 1
    } END {
      for (n = 2; n <= 5; ++n) if (n in rows) printf "%g %g %d\n", ns[n] / rows[n], 100 * fail[n] / cases[n], n
    }' "$docs/stability.csv" > "$tmp/speed-$t-$k.dat"
  done
done
gnuplot -e "dir='$tmp'; out='$docs/stability-speed.svg'" "$root/scripts/stability-speed.gp"
echo "wrote $docs/bit-growth.svg $docs/stability-failures.svg $docs/stability-speed.svg"
