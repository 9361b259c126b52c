# Run the workflow on a SLURM cluster (needs `pip install snakemake-executor-plugin-slurm`
# on the login node; the packages of requirements.lock on the compute nodes):
#   snakemake --profile profiles/slurm --config sweep='{size: large}'
# Adjust the account and partition to your site.
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
# Batch the sweep's points (group "sweep", rules/sweep.smk): each submission runs up to 50 of
# them one after another (about a CPU-second each), so the large grid is a handful of jobs.
group-components:
  - "sweep=50"
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 10       # minutes per job
  mem_mb: 2000
  cpus_per_task: 1
