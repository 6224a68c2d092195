#!/bin/sh
# The scaling runs of docs/shadows.md ("Scaling"): the exact method's
# precomputation on the bunny scene with the mesh decimated (CGAL edge
# collapse) to about 1k, 3k, 10k and 25k triangles, as shipped (75,408),
# and one Loop step over the 25k mesh (100,000), then on the 10k mesh with
# the light's side scaled by 1/2, 2 and 4. Each run is
#   nvis shadows SCENE --method exact --reference 0 --threads 2
# under /usr/bin/time (peak resident memory); results land in
# out/scaling/NAME/ and one line per run in out/scaling/runs.tsv:
#   name  triangles  light side  precompute wall [s]  build thread-s  inner nodes  pairs built  peak [MiB]
# NVIS_BIN: the nvis binary (default build/release/bin/nvis); NVIS_MESHES:
# the nvis_make_meshes tool (default build/release/apps/shadows/nvis_make_meshes).
# NVIS_SCALING: the run names to do (default all). Each run is skipped when
# its results.json exists; delete out/scaling/NAME to redo it.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${NVIS_BIN:-$root/build/release/bin/nvis}
tool=${NVIS_MESHES:-$root/build/release/apps/shadows/nvis_make_meshes}
out=$root/out/scaling
mkdir -p "$out/meshes"
[ -e "$root/scenes/bunny/bunny.off" ] || { echo "scaling.sh: scenes/bunny/bunny.off is missing; build the target nvis_real_meshes" >&2; exit 1; }

mesh() {  # name -> path of its mesh, made on first use
  case $1 in
    full) echo "$root/scenes/bunny/bunny.off" ;;
    d*k) f="$out/meshes/$1.off" k=${1#d}
         [ -e "$f" ] || "$tool" decimate "$root/scenes/bunny/bunny.off" "$f" "${k%k}000" >&2
         echo "$f" ;;
    l100k) f="$out/meshes/l100k.off"
           [ -e "$f" ] || "$tool" loop "$(mesh d25k)" "$f" >&2
           echo "$f" ;;
  esac
}

scene() {  # mesh name, light scale -> scene file
  f="$out/$1-light$2.json"
  python3 - "$root/scenes/bunny.json" "$(mesh "$1")" "$2" "$root/scenes" >"$f" <<'PY'
import json, os, sys
s = json.load(open(sys.argv[1]))
for m in s["meshes"]:
    m["file"] = os.path.join(sys.argv[4], m["file"]) if m["name"] != "bunny" else sys.argv[2]
k = float(sys.argv[3])
for l in s["lights"]:
    c = [sum(v[i] for v in l["vertices"]) / len(l["vertices"]) for i in range(3)]
    l["vertices"] = [[c[i] + k * (v[i] - c[i]) for i in range(3)] for v in l["vertices"]]
print(json.dumps(s, indent=1))
PY
  echo "$f"
}

run() {  # name mesh light-scale
  dir=$out/$1
  [ -e "$dir/results.json" ] && return 0
  mkdir -p "$dir"
  s=$(scene "$2" "$3")
  /usr/bin/time -f "%M" -o "$dir/peak-kib" "$bin" shadows "$s" --out "$dir" --method exact --reference 0 --threads 2 \
    >"$dir/stdout" 2>"$dir/stderr" || { echo "scaling.sh: $1 failed, see $dir/stderr" >&2; exit 1; }
  tri=$(python3 -c 'import sys; t = open(sys.argv[1]).read().split(); print(t[2] if t[0] == "OFF" else t[1])' "$(mesh "$2")")
  side=$(jq '.lights[0].vertices as $v | [range(3) | ($v[1][.] - $v[0][.]) | . * .] | add | sqrt' "$s")  # its first edge
  jq -r --arg n "$1" --arg t "$tri" --arg l "$side" --arg kib "$(tail -1 "$dir/peak-kib")" \
    '"\($n)\t\($t)\t\($l)\t\(.exact.precompute_seconds)\t\(.exact.build_thread_seconds)\t\(.exact.bsp_inner_nodes)\t\(.exact.pairs_built)\t\(($kib | tonumber) / 1024 | round)"' \
    "$dir/results.json" >>"$out/runs.tsv"
}

for r in ${NVIS_SCALING:-d1k d3k d10k d25k full l100k light0.5 light2 light4}; do
  case $r in
    light*) run "$r" d10k "${r#light}" ;;
    *) run "$r" "$r" 1 ;;
  esac
done
