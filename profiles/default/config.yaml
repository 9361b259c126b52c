# Used by every `snakemake` call in this folder (Snakemake's workflow profile).
# A build killed halfway is resumed by the ordinary build command: incomplete jobs rerun.
rerun-incomplete: true
printshellcmds: false
# Snakemake's own lock outlives a killed build and would then refuse the rerun; the workflow
# takes a lock of its own instead, which the system releases when the build dies
# (rules/common.smk, onstart).
nolock: true
