#!/usr/bin/env bash
# The demo `make demo` runs: nvis query on the bundled examples/queries.jsonl,
# answers in out/demo/answers.jsonl. Usage: scripts/demo.sh BUILD_DIR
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

out="$root/out/demo"
mkdir -p "$out"
input="$root/examples/queries.jsonl"
"$nvis" query < "$input" > "$out/answers.jsonl"

queries=$(wc -l < "$input")
errors=$(grep -c '"error"' "$out/answers.jsonl" || true)
echo "demo: answered $queries queries of examples/queries.jsonl ($errors of them deliberate errors)"
echo "demo: answers written to $out/answers.jsonl"
