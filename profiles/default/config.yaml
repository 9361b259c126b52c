# Used by every `snakemake` call in this folder (Snakemake's workflow profile).
# A build killed halfway is resumed by the ordinary build command: incomplete jobs rerun.
rerun-incomplete: true
printshellcmds: false
# Snakemake's own lock outlives a killed build and would then refuse the rerun; the workflow
# takes a lock of its own instead, which the system releases when the build dies
# (rules/common.smk, onstart).
nolock: true
# Jobs are picked in the order of their priorities (mems_accel.pipeline.steps.priority).
# Snakemake's default, an ILP solved at every round of scheduling, costs its own process more
# for a choice that the priorities already make on a few cores.
scheduler: greedy
# Snakemake's default rate limit, 100 jobs a second, starts a timer of one second at every round
# of scheduling, and each timer that fires starts a round of its own: the rounds multiply as
# jobs finish (764 in a cold build of 67 jobs), and each checks the inputs of every ready job.
# The same rate counted over ten seconds fires a tenth as often (113 rounds).
max-jobs-per-timespan: 1000/10s
# A failed job's log (which ends with the failing cell and why) is printed after Snakemake's
# own account of the job, so that it is the last thing a user reads.
show-failed-logs: true
