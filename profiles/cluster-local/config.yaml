# Run jobs through Snakemake's generic cluster executor with a local "scheduler": each job
# script is started in the background by submit.sh. The tests use it to exercise the
# submission path that a real cluster profile (profiles/slurm) takes.
executor: cluster-generic
cluster-generic-submit-cmd: "profiles/cluster-local/submit.sh"
jobs: 2
latency-wait: 5
rerun-incomplete: true
