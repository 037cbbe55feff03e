#!/usr/bin/env bash
# Generate the benchmark mesh ladders (Land et al. 2015) into meshes/generated/ with Gmsh:
#   land_beam_N{10,20,40,80}_o{1,2}.msh            (meshes/land_beam.geo, N divisions along x)
#   land_ellipsoid_h{4.0,3.0,2.0,1.4,1.0}_o{1,2}.msh (meshes/land_ellipsoid.geo, mesh size h)
# MSH 4.1 ASCII, one Gmsh thread. A mesh that exists and is newer than its .geo is skipped.
# Quiet: prints one line per mesh generated (name, nodes, cells, facets, seconds), and Gmsh's
# log only when Gmsh fails.
#
# usage: tools/make-meshes.sh [--only NAME] [--list] [--force]
#   --only NAME  make just this mesh (e.g. land_beam_N40_o2 or land_beam_N40_o2.msh)
#   --list       print the names of all meshes of the ladder and exit
#   --force      regenerate even when up to date
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out_dir="$root/meshes/generated"
GMSH="${GMSH:-gmsh}"

only=""
list=0
force=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --only) [[ $# -ge 2 ]] || { echo "make-meshes.sh: --only needs a mesh name" >&2; exit 2; }
            only="${2%.msh}"; only="${only##*/}"; shift 2 ;;
    --only=*) only="${1#--only=}"; only="${only%.msh}"; only="${only##*/}"; shift ;;
    --list) list=1; shift ;;
    --force) force=1; shift ;;
    -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "make-meshes.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done

# The ladder: "name geo-file gmsh-arguments...".
ladder=()
for n in 10 20 40 80; do
  for o in 1 2; do
    ladder+=("land_beam_N${n}_o${o} land_beam.geo -setnumber N $n -order $o")
  done
done
for h in 4.0 3.0 2.0 1.4 1.0; do
  for o in 1 2; do
    ladder+=("land_ellipsoid_h${h}_o${o} land_ellipsoid.geo -setnumber h $h -order $o")
  done
done

if [[ $list -eq 1 ]]; then
  for entry in "${ladder[@]}"; do echo "${entry%% *}.msh"; done
  exit 0
fi

if [[ -n "$only" ]]; then
  found=0
  for entry in "${ladder[@]}"; do [[ "${entry%% *}" == "$only" ]] && found=1; done
  if [[ $found -eq 0 ]]; then
    echo "make-meshes.sh: no mesh named '$only' in the ladder (see --list)" >&2
    exit 2
  fi
fi

command -v "$GMSH" >/dev/null 2>&1 || { echo "make-meshes.sh: '$GMSH' not found (install gmsh)" >&2; exit 2; }
mkdir -p "$out_dir"

# Counts from an MSH 4.1 ASCII file: nodes, and elements by dimension (3D cells, 2D facets).
count_msh() {
  awk '
    /^\$Nodes/    { getline; split($0, a, " "); nodes = a[2]; next }
    /^\$Elements/ { inel = 1; getline; nblocks = $1; next }
    /^\$EndElements/ { inel = 0 }
    inel && left == 0 && NF == 4 { dim = $1; left = $4; count[dim] += $4; next }
    inel && left > 0 { left--; next }
    END { printf "%d nodes, %d cells, %d facets", nodes, count[3], count[2] }
  ' "$1"
}

status=0
for entry in "${ladder[@]}"; do
  read -r name geo args <<<"$entry"
  [[ -z "$only" || "$name" == "$only" ]] || continue
  target="$out_dir/$name.msh"
  src="$root/meshes/$geo"
  if [[ $force -eq 0 && -f "$target" && "$target" -nt "$src" ]]; then
    continue
  fi
  tmp="$out_dir/.$name.tmp.msh"
  log="$out_dir/.$name.log"
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  if "$GMSH" -3 -nt 1 -format msh41 $args "$src" -o "$tmp" >"$log" 2>&1 && [[ -s "$tmp" ]] \
      && ! grep -q '^Error' "$log"; then
    mv -f "$tmp" "$target"
    rm -f "$log"
    end=$(date +%s.%N)
    printf '%s: %s, %.1f s\n' "meshes/generated/$name.msh" "$(count_msh "$target")" \
      "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')"
  else
    rm -f "$tmp"
    echo "make-meshes.sh: gmsh failed on $name (log: $log):" >&2
    tail -n 20 "$log" >&2
    status=1
  fi
done
exit $status
