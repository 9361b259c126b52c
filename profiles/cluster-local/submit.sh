#!/usr/bin/env bash
# A stand-in for sbatch/qsub: start the job script in the background, log the submission,
# print a job id.
set -euo pipefail
jobscript="${!#}"
mkdir -p logs/cluster
echo "$(date +%s) ${jobscript}" >> logs/cluster/submissions.log
nohup bash "${jobscript}" > "logs/cluster/$(basename "${jobscript}").out" 2>&1 &
echo $!
