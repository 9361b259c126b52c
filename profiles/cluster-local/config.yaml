# Run jobs through Snakemake's generic cluster executor with a local "scheduler": each job
# script is started in the background by submit.sh. The tests use it to exercise the
# submission path that a real cluster profile (profiles/slurm) takes.
executor: cluster-generic
cluster-generic-submit-cmd: "submit.sh"  # beside this file: Snakemake resolves it here
jobs: 2
latency-wait: 5
seconds-between-status-checks: 1  # a local stand-in answers at once
rerun-incomplete: true
# The sweep's points share the group "sweep" (rules/sweep.smk): up to this many go into one
# submission, so N points become ⌈N/2⌉ scheduler jobs.
group-components:
  - "sweep=2"
