#!/bin/sh
# Reproduce the seed paper's Fig. 1 (docs/fig1.svg): compile scripts/fig1.cpp
# against the header-only library and run it. Usage: scripts/fig1.sh [out.svg]
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/docs/fig1.svg}
bin=$(mktemp -d)/fig1
c++ -std=c++20 -O2 -frounding-math -ffp-contract=off -DCGAL_USE_GMPXX=1 -I"$here/kernels/include" -I"$here/lib/include" "$here/scripts/fig1.cpp" \
  -o "$bin" -lmpfr -lgmpxx -lgmp
"$bin" > "$out"
echo "wrote $out"
