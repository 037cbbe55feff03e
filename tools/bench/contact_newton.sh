#!/usr/bin/env bash
# The semi-smooth Newton of the 2D Hertz contact (configs/contact/hertz.yaml, hc = 0.05 mm): the
# residual norm at every iteration of every load step (PETSc's -snes_monitor) and the step lines
# with their active-set changes, into tools/bench/results/contact_newton_hertz.txt.
#   tools/bench/contact_newton.sh [build/poroheart]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
exe="${1:-$root/build/poroheart}"
out="$root/tools/bench/results/contact_newton_hertz.txt"
"$exe" run "$root/configs/contact/hertz.yaml" -o "$root/out/bench_contact_newton" --overwrite \
  --set mesh.parameters.hc=0.05 \
  --set 'solver.linear.petsc_options=-snes_monitor' 2>&1 | grep -E "SNES Function norm|^step|Newton iterations" > "$out"
echo "wrote $out"
