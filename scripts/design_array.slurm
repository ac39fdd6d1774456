#!/usr/bin/env bash
# A large design map (`stickslip design`) as a Slurm array job: task I of
# N computes the y rows of tile I/N, the last step merges the tiles into
# the bytes one run writes, with the heat map.
#
#   sbatch --array=1-32 scripts/design_array.slurm            # the tiles
#   sbatch --dependency=afterok:JOBID scripts/design_array.slurm merge
#
# Settings (environment, exported by sbatch): STICKSLIP (the binary),
# DESIGN_X and DESIGN_Y ("PARAM A:B:N"), DESIGN_DIR (shared output folder),
# DESIGN_FLAGS (the point's other flags, e.g. "--v 1.5 --mu 0.3
# --impact-gap 0.03 --restitution 0.5"). The tile count is the array size
# (at most the y rows); each tile's first line records its map, so the
# merge step checks the tiles and draws the PNG from them alone.
#SBATCH --job-name=stickslip-design
#SBATCH --cpus-per-task=16
#SBATCH --time=01:00:00
#SBATCH --output=design-%A_%a.log
set -euo pipefail

STICKSLIP=${STICKSLIP:-stickslip}
DESIGN_X=${DESIGN_X:-gap 0.005:0.12:256}
DESIGN_Y=${DESIGN_Y:-gamma 0.3:1.2:256}
DESIGN_DIR=${DESIGN_DIR:-design-tiles}
DESIGN_FLAGS=${DESIGN_FLAGS:---v 1.5 --mu 0.3 --impact-gap 0.03 --restitution 0.5}
mkdir -p "$DESIGN_DIR"

if [ "${1:-}" = merge ]; then
    exec "$STICKSLIP" design merge "$DESIGN_DIR"/tile-*.csv \
        --out "$DESIGN_DIR/design.csv" --png "$DESIGN_DIR/design.png"
fi

: "${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=1-N)}"
I=$SLURM_ARRAY_TASK_ID
N=${SLURM_ARRAY_TASK_COUNT:?}
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
# shellcheck disable=SC2086
"$STICKSLIP" design --x $DESIGN_X --y $DESIGN_Y --tile "$I/$N" $DESIGN_FLAGS \
    --out "$DESIGN_DIR/tile-$(printf %05d "$I").csv"
