#!/bin/sh
# The data and chart of docs/shadows-equal-error.svg: for each scene, the
# CPU time and RMSE of stratified sampling at every N of a sweep, and the
# exact image's, once as its render alone and once with the precomputation's
# thread-seconds added (the whole cost of the exact image).
#   scripts/equal-error.sh NAME SWEEP.json EXACT.json [NAME SWEEP.json EXACT.json ...]
# SWEEP.json: results.json of `nvis shadows S --method sampled --spp
# 16,64,256,1024,4096,16384 --reference 4096`; EXACT.json: of `--method
# both` (or exact) on the same scene and reference, so the RMSEs compare.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
dat=$root/docs/shadows-equal-error.dat
: >"$dat"
first=1
while [ $# -ge 3 ]; do
  name=$1 sweep=$2 exact=$3
  shift 3
  [ $first = 1 ] || printf '\n\n' >>"$dat"
  first=0
  jq -r --arg s "$name" '.images[] | select(.spp > 0) | "\($s)\tsampled\t\(.spp)\t\(.cpu_seconds)\t\(.rmse)"' \
    "$sweep" | sort -t"$(printf '\t')" -k3 -n >>"$dat"
  jq -r --arg s "$name" '.exact.build_thread_seconds as $b | .images[] | select(.name == "exact")
    | "\($s)\texact-render\t0\t\(.cpu_seconds)\t\(.rmse)\n\($s)\texact-total\t0\t\(.cpu_seconds + $b)\t\(.rmse)"' \
    "$exact" >>"$dat"
done
cd "$root" && gnuplot scripts/equal-error.gp
