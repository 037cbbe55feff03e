#!/usr/bin/env bash
# Installs what is missing, builds, and runs the tests.
#   tools/test.sh                  the default suite (unit, bad input, coarse verification, MPI)
#   tools/test.sh --verification   the full verification cases (the benchmark defaults; long)
#   tools/test.sh -- ARGS          extra arguments for ctest (e.g. -- -R land)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
labels=(-LE verification)
if [ "${1:-}" = "--verification" ]; then labels=(-L verification); shift; fi
[ "${1:-}" = "--" ] && shift
bash "$root/tools/build.sh"
jobs="${POROHEART_JOBS:-$(nproc)}"  # before OMP_NUM_THREADS=1, which nproc obeys
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
# mpirun (Open MPI) refuses root unless told; CI runs as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
cd "$root/build"
# In parallel (the MPI tests ask for 2 slots each: PROCESSORS 2).
ctest --output-on-failure -j "$jobs" "${labels[@]}" "$@"
