#!/bin/sh
# The seed paper's Fig. 3 table for the bundled scenes: polygons, BSP inner
# nodes in total, precomputation time, exact render time, 256-spp render
# time, and RMSE/PSNR of both images against the 4096-spp reference, with
# CPU seconds and the run's peak memory, as a Markdown table on stdout. Each scene runs `nvis shadows --method both`
# into out/table-<scene>/ (reference and visibility cache are reused there
# while the scene is unchanged; delete the folder to measure from scratch).
#   NVIS_BIN     the nvis or nvis-shadows binary (default build/release/bin/nvis);
#                both take the subcommand "shadows"
#   NVIS_SCENES  scene names under scenes/ (default "cornell default wuson")
#   NVIS_PRECOMPUTE  visible or all (default visible)
# Times are wall clock (CPU seconds in parentheses) on a possibly shared
# machine; the precomputation's CPU is its build thread-seconds.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${NVIS_BIN:-$root/build/release/bin/nvis}
scenes=${NVIS_SCENES:-"cornell default wuson"}
precompute=${NVIS_PRECOMPUTE:-visible}

echo "| scene | polygons | BSPs | BSP inner nodes | precomputation [s] | exact render [s] | 256 spp [s] | RMSE exact | PSNR exact [dB] | RMSE 256 spp | PSNR 256 spp [dB] | peak memory [MiB] |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for s in $scenes; do
  out=$root/out/table-$s
  "$bin" shadows "$root/scenes/$s.json" --out "$out" --method both --spp 256 --reference 4096 \
    --precompute "$precompute" >"$out.log" 2>"$out.err" || { echo "$s: failed, see $out.err" >&2; exit 1; }
  jq -r --arg s "$s" '
    (.images[] | select(.name == "exact")) as $e
    | (.images[] | select(.name == "sampled_256spp")) as $m
    | def r2: . * 100 | round / 100;
    "| \($s) | \(.polygons) | \(.exact.structures) | \(.exact.bsp_inner_nodes) | \(.exact.precompute_seconds | r2)"
      + (if .exact.from_cache then " (cached)" else " (\(.exact.build_thread_seconds | r2))" end)
      + " | \($e.seconds | r2) (\($e.cpu_seconds | r2)) | \($m.seconds | r2) (\($m.cpu_seconds | r2))"
      + " | \($e.rmse * 1e5 | round / 1e5) | \($e.psnr * 100 | round / 100)"
      + " | \($m.rmse * 1e5 | round / 1e5) | \($m.psnr | r2) | \(.peak_rss_mib | round) |"' "$out/results.json"
done
