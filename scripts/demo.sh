#!/usr/bin/env bash
# The demo `make demo` runs: the project's main job, exact soft shadows
# against stratified shadow-ray sampling (issue 6, the seed paper's
# Sect. 5.2), on the bundled default scene; then a short tour of
# `nvis query` on examples/queries.jsonl. Usage: scripts/demo.sh BUILD_DIR
#   NVIS_DEMO_SCENE  scene file (default scenes/default.json)
#   NVIS_DEMO_SPP    samples per pixel of the sampled image (default 256)
# The 4096-spp reference and the visibility precomputation are cached in
# out/demo/, so a second run only renders.
set -euo pipefail

if [ $# -ne 1 ]; then
  echo "usage: $0 BUILD_DIR   (a configured and built nvis build tree, e.g. build/release)" >&2
  exit 2
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "$1" && pwd)"
nvis="$build/bin/nvis"
if [ ! -x "$nvis" ]; then
  echo "demo: $nvis not found; build first (make build)" >&2
  exit 1
fi
scene="${NVIS_DEMO_SCENE:-$root/scenes/default.json}"
spp="${NVIS_DEMO_SPP:-256}"

out="$root/out/demo"
mkdir -p "$out"
echo "demo: exact soft shadows of $scene against ${spp}-spp sampling (first run: precomputation and a 4096-spp reference)"
"$nvis" shadows "$scene" --out "$out" --method both --spp "$spp" --reference 4096

table="$out/table.md"
jq -r --arg s "$(basename "$scene" .json)" --arg spp "$spp" '
  (.images[] | select(.name == "exact")) as $e
  | (.images[] | select(.name == "sampled_\($spp)spp")) as $m
  | "| scene | polygons | BSP inner nodes | precomputation [s] | exact render [s] | \($spp) spp [s] | RMSE exact | RMSE \($spp) spp | peak memory [MiB] |",
    "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    "| \($s) | \(.polygons) | \(.exact.bsp_inner_nodes) | \(.exact.precompute_seconds * 100 | round / 100)"
    + (if .exact.from_cache then " (cached)" else "" end)
    + " | \($e.seconds * 100 | round / 100) | \($m.seconds * 100 | round / 100)"
    + " | \($e.rmse * 1e6 | round / 1e6) | \($m.rmse * 1e6 | round / 1e6) | \(.peak_rss_mib | round) |"' \
  "$out/results.json" > "$table"
cat "$table"
show() { printf 'demo: %-18s %s\n' "$1" "$2"; }
show "exact image" "$out/exact.png"
show "${spp}-spp image" "$out/sampled_${spp}spp.png"
show "difference images" "$out/diff_exact.png, $out/diff_sampled_${spp}spp.png (against the reference)"
show "reference image" "$out/reference_4096spp.png"
show "table" "$table (all figures: $out/results.json)"

input="$root/examples/queries.jsonl"
"$nvis" query < "$input" > "$out/answers.jsonl"
queries=$(wc -l < "$input")
errors=$(grep -c '"error"' "$out/answers.jsonl" || true)
echo "demo: nvis query answered $queries queries of examples/queries.jsonl ($errors of them deliberate errors): $out/answers.jsonl"
