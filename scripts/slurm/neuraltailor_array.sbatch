#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# One task of a Slurm job array running `neuraltailor run` over a shared
# folder of scans: each task takes its shard of the sorted input list from
# Slurm's array variables and writes into the one output folder (its own
# run_report.shard-I-of-N.json). Submit, then merge the reports when all
# tasks are done:
#
#   job=$(sbatch --parsable --array=0-15 --export=ALL,NT=neuraltailor,CONFIG=configs/neuraltailor.yaml,INPUT=scans,OUTPUT=patterns \
#         scripts/slurm/neuraltailor_array.sbatch)
#   sbatch --dependency=afterany:$job --wrap "neuraltailor merge-reports patterns"
#
# COMMAND=synth runs `neuraltailor synth CONFIG --output OUTPUT` the same way.
#SBATCH --job-name=neuraltailor
#SBATCH --cpus-per-task=1
#SBATCH --output=neuraltailor-%A_%a.log
set -euo pipefail
nt=${NT:-neuraltailor}
threads=${SLURM_CPUS_PER_TASK:-1}
case ${COMMAND:-run} in
  run) exec "$nt" run "$CONFIG" --input "$INPUT" --output "$OUTPUT" --threads "$threads" --quiet ;;
  synth) exec "$nt" synth "$CONFIG" --output "$OUTPUT" --threads "$threads" --quiet ${SYNTH_ARGS:-} ;;
  *) echo "COMMAND must be run or synth, not ${COMMAND}" >&2; exit 2 ;;
esac
