#!/usr/bin/env bash
# The demo `make demo` runs: the project's main job, exact soft shadows
# against stratified shadow-ray sampling (the seed paper's Sect. 5.2), on
# the bundled default scene (a roof lattice) and on a scanned mesh (the
# wuson scene, from Debian's assimp-testmodels); then a short tour of
# `nvis query` on examples/queries.jsonl. Usage: scripts/demo.sh BUILD_DIR
#   NVIS_DEMO_SCENES  scene names under scenes/ (default "default wuson")
#   NVIS_DEMO_SPP     samples per pixel of the sampled image (default 256)
# Sampled images at 16 .. 4096 spp are rendered too, for the equal-error
# column: the fewest samples whose image is as close to the reference as
# the exact image is, and their CPU time.
# The 4096-spp references are cached in out/demo/<scene>/, so a second run
# only precomputes and renders.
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
scenes="${NVIS_DEMO_SCENES:-default wuson}"
spp="${NVIS_DEMO_SPP:-256}"
spp_list="$(printf '%s\n' 16 64 "$spp" 1024 4096 | sort -nu | paste -sd, -)"

table="$root/out/demo/table.md"
mkdir -p "$root/out/demo"
{
  echo "| scene | polygons | BSP inner nodes | per polygon | precomputation [s] | exact render CPU [s] | ${spp} spp CPU [s] | exact / ${spp} spp | RMSE exact | RMSE ${spp} spp | sampling at the exact RMSE | peak memory [MiB] |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: |"
} > "$table"
for name in $scenes; do
  out="$root/out/demo/$name"
  mkdir -p "$out"
  echo "demo: exact soft shadows of scenes/$name.json against ${spp}-spp sampling (first run: a 4096-spp reference too)"
  "$nvis" shadows "$root/scenes/$name.json" --out "$out" --method both --spp "$spp_list" --reference 4096
  jq -r --arg s "$name" --arg spp "$spp" '
    (.images[] | select(.name == "exact")) as $e
    | (.images[] | select(.name == "sampled_\($spp)spp")) as $m
    | def r2: . * 100 | round / 100;
    ([.images[] | select(.name | startswith("sampled_")) | select(.rmse <= $e.rmse)] | sort_by(.spp) | first) as $q
    | ([.images[] | select(.name | startswith("sampled_")) | .spp] | max) as $top
    | (if $q then "\($q.spp) spp, \($q.cpu_seconds | r2) s CPU" else "not reached by \($top) spp" end) as $equal
    | "| \($s) | \(.polygons) | \(.exact.bsp_inner_nodes) | \(.exact.bsp_inner_nodes / .polygons | r2)"
    + " | \(.exact.precompute_seconds | r2) | \($e.cpu_seconds | r2) | \($m.cpu_seconds | r2) | \($e.cpu_seconds / $m.cpu_seconds | r2)"
    + " | \($e.rmse * 1e6 | round / 1e6) | \($m.rmse * 1e6 | round / 1e6) | \($equal) | \(.peak_rss_mib | round) |"' \
    "$out/results.json" >> "$table"
done
cat "$table"
show() { printf 'demo: %-18s %s\n' "$1" "$2"; }
for name in $scenes; do
  out="$root/out/demo/$name"
  show "$name" "$out/exact.png, $out/sampled_${spp}spp.png, differences against the reference: $out/diff_exact.png, $out/diff_sampled_${spp}spp.png"
done
show "table" "$table (all figures: out/demo/<scene>/results.json)"

input="$root/examples/queries.jsonl"
answers="$root/out/demo/answers.jsonl"
"$nvis" query < "$input" > "$answers"
queries=$(wc -l < "$input")
errors=$(grep -c '"error"' "$answers" || true)
echo "demo: nvis query answered $queries queries of examples/queries.jsonl ($errors of them deliberate errors): $answers"
echo "demo: Python: /usr/bin/python3 -m venv --system-site-packages venv && venv/bin/pip install --no-build-isolation ./python, then import nvis (docs/python.md)"
