#!/usr/bin/env bash
# The main job: install what is missing, build, and run a scene.
#   tools/run.sh [CONFIG] [ARGS...]     (ARGS go to `poroheart run`, e.g. -o DIR, --set key=value)
# Default CONFIG: the porous heart (configs/porous_heart.yaml, the coarse quick version: ~7k Tet4,
# 0.9 s in 1 ms steps, a few minutes); then tools/render_heart.py draws its pictures.
# The heart's fibers come from a synthetic DTI volume that tools/make_heart_fibers.sh makes first.
# The full scene: tools/run.sh configs/porous_heart.yaml --set mesh.parameters.h=1.6
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
# The heart scenes' default fibers: the synthetic DTI volume (meshes/generated/heart_dti_*; made
# once, about 10 s; nothing when up to date).
bash "$root/tools/make_heart_fibers.sh"
config="${1:-$root/configs/porous_heart.yaml}"
[ $# -gt 0 ] && shift
# One thread per MPI rank: the BLAS under MUMPS must not oversubscribe the cores.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
# The main job replaces its own previous run (poroheart refuses to without --overwrite).
exec "$root/build/poroheart" run "$config" --overwrite "$@"
