#!/usr/bin/env bash
# The main job: install what is missing, build, and run a scene.
#   tools/run.sh [CONFIG] [ARGS...]     (ARGS go to `poroheart run`, e.g. -o DIR, --set key=value)
# Default CONFIG: the most complete scene there is (for now the Land et al. Problem 2 ventricle).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
config="${1:-$root/configs/benchmarks/land_p2.yaml}"
[ $# -gt 0 ] && shift
# One thread per MPI rank: the BLAS under MUMPS must not oversubscribe the cores.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
exec "$root/build/poroheart" run "$config" "$@"
