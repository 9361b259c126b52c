# Used by every `snakemake` call in this folder (Snakemake's workflow profile).
# A build killed halfway is resumed by the ordinary build command: incomplete jobs rerun.
rerun-incomplete: true
printshellcmds: false
