#!/bin/sh
# The visible region of a light polygon in 3-D seen from four points
# (docs/visible-region-3d.svg): compile scripts/visible-region-3d.cpp against
# the header-only library and run it. Usage: scripts/visible-region-3d.sh [out.svg]
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/docs/visible-region-3d.svg}
bin=$(mktemp -d)/visible-region-3d
c++ -std=c++20 -O2 -frounding-math -ffp-contract=off -DCGAL_USE_GMPXX=1 -I"$here/kernels/include" -I"$here/lib/include" \
  "$here/scripts/visible-region-3d.cpp" -o "$bin" -lmpfr -lgmpxx -lgmp
"$bin" > "$out"
echo "wrote $out"
