#!/usr/bin/env bash
# The attractor analyses as Slurm array jobs (the sibling of map_array.slurm):
# task I of N computes tile I/N, the merge step joins the tiles into exactly
# the single run's output.
#
#   JOB=basins  sbatch --array=1-16 scripts/attractors_array.slurm
#   JOB=basins  sbatch --dependency=afterok:JOBID scripts/attractors_array.slurm merge
#
# JOB picks the analysis:
#   diagram  `stickslip diagram --tile I/N` over its values (not --follow);
#            merged by concatenating the tiles in order (tile 1 has the header)
#   basins   `stickslip basins --tile I/N` over its starts; merged by
#            `basins --merge` with the same flags (CSV of the starts; add
#            --json to FLAGS for the attractors)
#   map      `stickslip map --lyapunov --tile I/N` over its mu rows; merged
#            by `map merge`
# Settings (environment, exported by sbatch): STICKSLIP (the binary), FLAGS
# (the analysis' own flags, the same for every task and the merge, e.g.
# "--v 1.5 --mu 0.55 --impact-gap 0.03 --starts 4096" for basins or
# "--v 0.2:2.8:256 --mu 0.05:0.95:256 --impact-gap 0.03" for map), DIR
# (shared output folder).
#SBATCH --job-name=stickslip-attractors
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --output=attractors-%A_%a.log
set -euo pipefail

STICKSLIP=${STICKSLIP:-stickslip}
JOB=${JOB:?set JOB to diagram, basins or map}
DIR=${DIR:-$JOB-tiles}
FLAGS=${FLAGS:-}
mkdir -p "$DIR"

if [ "${1:-}" = merge ]; then
    # FLAGS is a list of words (SC2086: split on purpose).
    # shellcheck disable=SC2086
    case $JOB in
        diagram) cat "$DIR"/tile-*.csv > "$DIR/$JOB.csv" ;;
        basins) "$STICKSLIP" basins $FLAGS --merge "$DIR"/tile-*.csv > "$DIR/$JOB.csv" ;;
        map) exec "$STICKSLIP" map merge "$DIR"/tile-*.csv --out "$DIR/$JOB.csv" ;;
        *) echo "unknown JOB $JOB" >&2; exit 2 ;;
    esac
    exit 0
fi

: "${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=1-N)}"
I=$SLURM_ARRAY_TASK_ID
N=${SLURM_ARRAY_TASK_COUNT:?}
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
OUT="$DIR/tile-$(printf %05d "$I").csv"
# shellcheck disable=SC2086
case $JOB in
    diagram) "$STICKSLIP" diagram $FLAGS --tile "$I/$N" --out "$OUT" ;;
    basins) "$STICKSLIP" basins $FLAGS --tile "$I/$N" --out "$OUT" ;;
    map) "$STICKSLIP" map $FLAGS --lyapunov --tile "$I/$N" --out "$OUT" ;;
    *) echo "unknown JOB $JOB" >&2; exit 2 ;;
esac
