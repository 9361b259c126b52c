# Rebuilds every result, figure and the report of the MEMS accelerometer models.
#   snakemake --cores all          build everything
#   snakemake --cores all -n       show what would run
# Rules live in rules/, grouped by stage; paths come from mems_accel.paths.

include: "rules/common.smk"
include: "rules/notebooks.smk"
include: "rules/sweep.smk"
include: "rules/report.smk"


rule all:
    input:
        rules.report.output,
    default_target: True
