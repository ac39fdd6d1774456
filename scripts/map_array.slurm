#!/usr/bin/env bash
# A large regime map as a Slurm array job: task I of N computes the mu rows
# of tile I/N (`stickslip map --tile I/N`), the last step merges the tiles.
#
#   sbatch --array=1-32 scripts/map_array.slurm            # the tiles
#   sbatch --dependency=afterok:JOBID scripts/map_array.slurm merge
#
# Settings (environment, exported by sbatch): STICKSLIP (the binary),
# MAP_V and MAP_MU (A:B:N grids), MAP_DIR (shared output folder), MAP_FLAGS
# (extra map flags, e.g. "--adaptive --beta 0.3"). The tile count is the
# array size; each tile's first line records its map (grid, method,
# parameters), so the merge step checks the tiles and draws the PNG from
# them alone.
#SBATCH --job-name=stickslip-map
#SBATCH --cpus-per-task=16
#SBATCH --time=01:00:00
#SBATCH --output=map-%A_%a.log
set -euo pipefail

STICKSLIP=${STICKSLIP:-stickslip}
MAP_V=${MAP_V:-0.05:2.75:4096}
MAP_MU=${MAP_MU:-0.02:1.2:4096}
MAP_DIR=${MAP_DIR:-map-tiles}
MAP_FLAGS=${MAP_FLAGS:-}
mkdir -p "$MAP_DIR"

if [ "${1:-}" = merge ]; then
    exec "$STICKSLIP" map merge "$MAP_DIR"/tile-*.csv --out "$MAP_DIR/map.csv" \
        --png "$MAP_DIR/map.png"
fi

: "${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=1-N)}"
I=$SLURM_ARRAY_TASK_ID
N=${SLURM_ARRAY_TASK_COUNT:?}
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
# shellcheck disable=SC2086
"$STICKSLIP" map --v "$MAP_V" --mu "$MAP_MU" --tile "$I/$N" $MAP_FLAGS \
    --out "$MAP_DIR/tile-$(printf %05d "$I").csv"
