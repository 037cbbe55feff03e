#!/usr/bin/env bash
# The main job: install what is missing, build, and run a scene.
#   tools/run.sh                        the porous heart at the seed's resolution (configs/porous_heart.yaml
#                                       with h = 1.6 mm: 88k Tet4, 0.9 s in 1 ms steps; about 2 min on
#                                       2 ranks, which it runs on when the machine has 2 cores or more)
#   tools/run.sh --quick [ARGS...]      its coarse quick version (h = 4 mm, 7k Tet4; about 13 s, 1 process)
#   tools/run.sh CONFIG [ARGS...]       any scene, 1 process
# ARGS go to `poroheart run` (e.g. -o DIR, --set key=value); then tools/render_heart.py draws the
# heart's pictures. The heart's fibers come from a synthetic DTI volume that
# tools/make_heart_fibers.sh makes first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
# The heart scenes' default fibers: the synthetic DTI volume (meshes/generated/heart_dti_*; made
# once, about 10 s; nothing when up to date).
bash "$root/tools/make_heart_fibers.sh"
heart="$root/configs/porous_heart.yaml"
ranks=1
if [ $# -eq 0 ]; then
  config="$heart"
  set -- --set mesh.parameters.h=1.6
  [ "$(nproc)" -ge 2 ] && ranks=2  # before OMP_NUM_THREADS=1, which nproc obeys
elif [ "$1" = "--quick" ]; then
  config="$heart"
  shift
else
  config="$1"
  shift
fi
# One thread per MPI rank: the BLAS under MUMPS must not oversubscribe the cores.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
# The main job replaces its own previous run (poroheart refuses to without --overwrite).
if [ "$ranks" -eq 1 ]; then
  exec "$root/build/poroheart" run "$config" --overwrite "$@"
fi
# mpirun (Open MPI) refuses root unless told (a fresh container often runs as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
exec mpirun -np "$ranks" "$root/build/poroheart" run "$config" --overwrite "$@"
