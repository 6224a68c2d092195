#!/bin/sh
# The data of docs/shadows-time-rmse.svg from two results.json files of
# `nvis shadows` on the default scene (one with --method both --spp 256, one
# with --method sampled --spp 16,64,1024,4096, same --out so the reference
# is shared), then the chart: scripts/shadows-chart.sh A.json B.json
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
jq -rs '[.[].images[]] | unique_by(.name) | sort_by(.spp)
        | .[] | "\(if .spp == 0 then "exact" else "N=\(.spp)" end) \(.cpu_seconds) \(.seconds) \(.rmse)"' "$@" \
  >"$root/docs/shadows-time-rmse.dat"
cd "$root" && gnuplot scripts/shadows-chart.gp
