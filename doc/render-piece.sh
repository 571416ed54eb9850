#!/bin/sh
# render-piece.sh: one task of a job array renders one piece of a nullray render.
#
# Slurm runs it once per array index (SLURM_ARRAY_TASK_ID), a Kubernetes Indexed Job once per
# completion index (JOB_COMPLETION_INDEX); run by hand, set TASK. Every task writes its own
# file; `nullray merge` joins them afterwards (doc/scale-out.md).
#
#   MODE=samples (default): task i renders samples i*COUNT .. i*COUNT+COUNT-1 of every pixel
#                           into piece-NNN.exr; merge them.
#   MODE=frames:            task i renders frame FIRST_FRAME+i of the animation FIRST_FRAME ..
#                           LAST_FRAME into the file POV-Ray would name (scene007.png ...).
# OPTIONS holds any other options, the same for every task (--seed, --integrator, +KI0 +KF2).
#
#SBATCH --job-name=nullray-piece
#SBATCH --array=0-15
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=16
#SBATCH --time=04:00:00
#SBATCH --output=piece-%a.log
set -eu
task=${SLURM_ARRAY_TASK_ID:-${JOB_COMPLETION_INDEX:-${TASK:?set TASK, or run under Slurm or Kubernetes}}}
SCENE=${SCENE:?set SCENE to the scene file}
WIDTH=${WIDTH:-1920} HEIGHT=${HEIGHT:-1080}
NULLRAY=${NULLRAY:-nullray}
# all the cores the scheduler gave this task (0: every core of the machine)
threads=${SLURM_CPUS_PER_TASK:-0}
case ${MODE:-samples} in
samples)
    COUNT=${COUNT:-64}
    # shellcheck disable=SC2086 # OPTIONS is several words
    exec "$NULLRAY" -q -W "$WIDTH" -H "$HEIGHT" --threads "$threads" ${OPTIONS:-} \
        --samples "$((task * COUNT)):$COUNT" "$SCENE" -o "$(printf 'piece-%03d.exr' "$task")"
    ;;
frames)
    FIRST_FRAME=${FIRST_FRAME:-1} LAST_FRAME=${LAST_FRAME:?set LAST_FRAME}
    SPP=${SPP:-256}
    name=$(basename "$SCENE")
    # shellcheck disable=SC2086
    exec "$NULLRAY" -q -W "$WIDTH" -H "$HEIGHT" --threads "$threads" -s "$SPP" ${OPTIONS:-} \
        --initial-frame "$FIRST_FRAME" --final-frame "$LAST_FRAME" \
        --frame "$((FIRST_FRAME + task))" "$SCENE" -o "${name%.*}.png"
    ;;
*)
    echo "render-piece.sh: MODE is samples or frames, not '$MODE'" >&2
    exit 2
    ;;
esac
