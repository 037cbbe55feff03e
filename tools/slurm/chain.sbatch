#!/usr/bin/env bash
# A long poroheart run as a chain of SLURM jobs: each job runs until just before its time limit,
# stops cleanly (checkpoint, summary.json "interrupted", exit 4) and queues the next job, which
# continues from the checkpoint; the chain ends when the run is done (exit 0) or fails (2, 3).
#
#   sbatch tools/slurm/chain.sbatch                      # the porous heart into runs/porous_heart
#   CONFIG=my.yaml RUN_DIR=runs/my sbatch --export=ALL tools/slurm/chain.sbatch [--set KEY=VALUE ...]
# (arguments after the script go to `poroheart run`, in every job of the chain). ctest
# interrupt_slurm runs the chain with stand-ins for srun and sbatch.
#
# --max-wall-time leaves 5 minutes of the 2 h allocation for the stop itself and the job's end;
# --signal is the safety net: SIGUSR1 to every task 2 minutes before the limit also stops the
# run cleanly (it would otherwise get SIGTERM, then SIGKILL after KillWait).
#SBATCH --job-name=poroheart
#SBATCH --ntasks=64
#SBATCH --time=02:00:00
#SBATCH --signal=USR1@120
#SBATCH --open-mode=append
#SBATCH --output=poroheart-chain.log
set -u
CONFIG="${CONFIG:-configs/porous_heart.yaml}"
RUN_DIR="${RUN_DIR:-runs/porous_heart}"
LIMIT="${LIMIT:-1h55m}"
POROHEART="${POROHEART:-build/poroheart}"

# Continue a run that stopped (or was killed) after a checkpoint; otherwise start afresh.
restart=()
if ls "$RUN_DIR"/checkpoint_*.h5 >/dev/null 2>&1 && ! grep -q '"status": "success"' "$RUN_DIR/summary.json" 2>/dev/null; then
  restart=(--restart "$RUN_DIR")
fi
srun "$POROHEART" run "$CONFIG" -o "$RUN_DIR" --quiet --max-wall-time "$LIMIT" "${restart[@]}" "$@"
code=$?
if [ "$code" -eq 4 ]; then  # stopped at the limit: this job is done once the next one is queued
  sbatch --export=ALL,CONFIG="$CONFIG",RUN_DIR="$RUN_DIR",LIMIT="$LIMIT",POROHEART="$POROHEART" "$0" "$@"
  exit $?
fi
exit "$code"
