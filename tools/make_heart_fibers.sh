#!/usr/bin/env bash
# The porous heart's fibers "reconstructed from DTI": a synthetic diffusion tensor volume of the
# idealised biventricle (meshes/biventricle.geo), which configs/porous_heart.yaml and its variants
# (configs/heart_no_perfusion.yaml, configs/heart_electromechanics.yaml) load by default through
# the DTI import (fibers: {dti: ..._tensor.nii.gz, fa: ..._FA.nii.gz, fa_min: 0.1}). Writes
#   meshes/generated/heart_dti_tensor.nii.gz   (4D, 6 volumes, FSL dtifit order Dxx Dxy Dxz Dyy Dyz Dzz)
#   meshes/generated/heart_dti_FA.nii.gz       (fractional anisotropy; 0 outside the mask)
#   meshes/generated/heart_dti_V1.nii.gz       (principal eigenvector, for viewers)
# unless they exist and are newer than meshes/biventricle.geo, tools/make_heart_dti.py,
# tools/make_synthetic_dti.py and this script (--force: always).
#
# How: meshes the biventricle at h = 1.6 mm (the full scene's mesh, ~88k Tet4; cached in
# meshes/generated/ as the scene caches it, through `poroheart check`), computes its LDRB fibers
# with the parameters of the config's rule-based alternative (endo [lv_endo, rv_endo], epi epi,
# base base, helix +60 deg endo .. -60 deg epi), and turns them into tensors with
# tools/make_heart_dti.py: 1 mm voxels over the whole heart (+ 2 voxels margin), mask one voxel
# beyond the surface, eigenvalues 1.7/0.5/0.3e-3 mm^2/s, 5 % symmetric tensor noise (seed 1).
# The finest mesh is the source so that the volume is as close to the mesh-independent rule as
# 1 mm voxels allow; the same volume then serves every mesh size (h = 5, 4, 1.6: every node finds
# valid voxels). About 10 s (most of it Gmsh on a clean clone); a second call that finds the
# files up to date does nothing.
#
# usage: tools/make_heart_fibers.sh [--exe PATH] [--force]
#   --exe PATH  the poroheart binary (default: build/poroheart)
#   --force     regenerate even when up to date
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="$root/build/poroheart"
force=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --exe) [[ $# -ge 2 ]] || { echo "make_heart_fibers.sh: --exe needs a path" >&2; exit 2; }
           exe="$2"; shift 2 ;;
    --exe=*) exe="${1#--exe=}"; shift ;;
    --force) force=1; shift ;;
    -h|--help) sed -n '2,24p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "make_heart_fibers.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done

out_dir="$root/meshes/generated"
prefix="$out_dir/heart_dti"
outputs=("${prefix}_tensor.nii.gz" "${prefix}_FA.nii.gz" "${prefix}_V1.nii.gz")
inputs=("$root/meshes/biventricle.geo" "$root/tools/make_heart_dti.py" "$root/tools/make_synthetic_dti.py"
        "$root/tools/make_heart_fibers.sh")
py=/usr/bin/python3

up_to_date() {
  local o i
  for o in "${outputs[@]}"; do
    [[ -s "$o" ]] || return 1
    for i in "${inputs[@]}"; do [[ "$o" -nt "$i" ]] || return 1; done
  done
}

mkdir -p "$out_dir"
# Concurrent calls (e.g. tools/run.sh while ctest runs) make the volume once: the second waits for
# the first and then finds the files up to date.
if command -v flock >/dev/null 2>&1; then
  exec 9>"$out_dir/.heart_dti.lock"
  flock 9
fi
if [[ $force -eq 0 ]] && up_to_date; then
  exit 0
fi
[[ -x "$exe" ]] || { echo "make_heart_fibers.sh: $exe not found (build first: tools/build.sh, or give --exe)" >&2; exit 2; }

start=$(date +%s.%N)
tmp="$(mktemp -d "$out_dir/.heart_dti.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
ldrb=('endo=[lv_endo,rv_endo]' epi=epi base=base alpha_endo=60 alpha_epi=-60)

# 1. The mesh (the scene's own meshing and cache), with the rule-based fibers so that the check
#    does not need the volume it is about to make.
log="$("$exe" check "$root/configs/porous_heart.yaml" --set mesh.parameters.h=1.6 \
        --set 'fibers={rule: ldrb, endo: [lv_endo, rv_endo], epi: epi, base: base, alpha_endo: 60, alpha_epi: -60}' 2>&1)" \
  || { echo "make_heart_fibers.sh: meshing the biventricle failed:" >&2; echo "$log" >&2; exit 1; }
mesh="$(sed -n 's/^mesh: \(.*\.msh\), .*/\1/p' <<<"$log" | head -n 1)"
[[ -n "$mesh" && -f "$mesh" ]] || { echo "make_heart_fibers.sh: no mesh file in the check's output:" >&2; echo "$log" >&2; exit 1; }

# 2. LDRB fibers on it (the config's rule-based alternative).
"$exe" fibers "$mesh" --from ldrb "${ldrb[@]}" -o "$tmp/ldrb.vtu" >"$tmp/fibers.log" 2>&1 \
  || { echo "make_heart_fibers.sh: LDRB fibers failed:" >&2; cat "$tmp/fibers.log" >&2; exit 1; }

# 3. The tensor volume: 1 mm voxels, 5 % noise. VTK's threaded (SMP) locator/probe makes a few
#    hundred voxels differ in their last digits from run to run; its sequential backend makes the
#    volume the same every time (same time here, ~1.3 s).
VTK_SMP_BACKEND_IN_USE=Sequential "$py" "$root/tools/make_heart_dti.py" "$tmp/ldrb.vtu" --out "$tmp/heart_dti" --spacing 1 --noise 0.05 --seed 1 \
  >"$tmp/dti.log" 2>&1 \
  || { echo "make_heart_fibers.sh: tools/make_heart_dti.py failed:" >&2; cat "$tmp/dti.log" >&2; exit 1; }
for o in "${outputs[@]}"; do
  mv -f "$tmp/$(basename "$o")" "$o"
done
end=$(date +%s.%N)
printf 'meshes/generated/heart_dti_{tensor,FA,V1}.nii.gz: %s, from the LDRB fibers of %s; %.1f s\n' \
  "$(head -n 1 "$tmp/dti.log" | sed -n 's/^wrote [^:]*: \(.*voxels of [^,]*\).*/\1/p')" \
  "$(basename "$mesh")" "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')"
