#!/usr/bin/env bash
# The real-mesh scenes' input files, from Debian packages (not committed):
#   scripts/meshes.sh TOOL SCENES_DIR NAME...
# TOOL is the nvis_make_meshes program; NAME is one of
#   wuson  Wuson.off, 3,732 triangles (assimp-testmodels, BSD-3-Clause)
#   lion   ChineseDragon-10kv.off, 19,994 triangles: a Chinese guardian lion
#          (libcgal-demo's data, under CGAL's licence as Debian ships it)
#   bunny  bunny00.off, 75,408 triangles, the Stanford bunny as CGAL's data
#          ships it
#   ground the 16 x 16-tile ground the scenes stand on
# Each file is checked against scenes/meshes.sha256, so a changed package
# is reported instead of measured silently. Files already in place and
# matching are left alone.
set -euo pipefail

tool=$1
dir=$2
shift 2
assimp=/usr/share/assimp/models/OFF/Wuson.off
cgal=/usr/share/doc/libcgal-dev/data.tar.gz

need() {
  [ -e "$1" ] || { echo "meshes.sh: $1 is missing; install $2 (scripts/install-deps.sh)" >&2; exit 1; }
}

check() {
  local file=$1 want
  want=$(awk -v f="$(basename "$file")" '$2 == f {print $1}' "$dir/meshes.sha256")
  [ -n "$want" ] || { echo "meshes.sh: no checksum for $file in $dir/meshes.sha256" >&2; exit 1; }
  local got
  got=$(sha256sum "$file" | cut -d' ' -f1)
  if [ "$got" != "$want" ]; then
    echo "meshes.sh: $file has checksum $got, not $want: the package that ships it changed" >&2
    exit 1
  fi
}

# The member `path` of the CGAL data archive, into `out`.
from_cgal() {
  need "$cgal" libcgal-demo
  tar -xzf "$cgal" -O "$1" > "$2.part"
  mv "$2.part" "$2"
}

made() {
  [ -e "$1" ] && check "$1" 2> /dev/null
}

for name in "$@"; do
  case $name in
    wuson)
      mkdir -p "$dir/wuson"
      made "$dir/wuson/wuson.off" || { need "$assimp" assimp-testmodels; cp "$assimp" "$dir/wuson/wuson.off"; }
      check "$dir/wuson/wuson.off" ;;
    lion)
      mkdir -p "$dir/lion"
      made "$dir/lion/lion.off" || from_cgal data/meshes/ChineseDragon-10kv.off "$dir/lion/lion.off"
      check "$dir/lion/lion.off" ;;
    bunny)
      mkdir -p "$dir/bunny"
      made "$dir/bunny/bunny.off" || from_cgal data/meshes/bunny00.off "$dir/bunny/bunny.off"
      check "$dir/bunny/bunny.off" ;;
    ground)
      mkdir -p "$dir/ground"
      made "$dir/ground/tiles16.obj" || "$tool" ground "$dir/ground/tiles16.obj" 16 4 > /dev/null
      check "$dir/ground/tiles16.obj" ;;
    *)
      echo "meshes.sh: no mesh named $name" >&2
      exit 2 ;;
  esac
done
