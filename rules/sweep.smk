# Dual-axis maximum linear operating frequency: one job per (k, c, F) grid point, gathered by
# the sweep notebook. `sweep.size: large` in the config enlarges the grid; profiles/ has the
# settings to run the points on a cluster.
#
# Each point is a job of its own, on a cluster a submission of its own, and belongs to no
# group: when one job of a group fails, Snakemake removes the outputs of every job in the
# group, so a point that failed would take its finished partners with it.


rule sweep_point:
    input:
        numeric=str(paths.RESULTS / "dual_axis_derivation" / "numeric.json"),
        code=code(paths.PACKAGE / "pipeline" / "sweep_point.py"),
    output:
        str(paths.sweep_point("{k}", "{c}", "{F}")),
    log:
        "logs/sweep/k{k}_c{c}_F{F}.log",
    benchmark:
        "benchmarks/sweep/k{k}_c{c}_F{F}.tsv"
    # Read by the sweep, as the derivation is by the points (steps.priority).
    priority: 100
    resources:
        runtime=10,
    params:
        **keyed_params(SWEEP_POINT_KEYS),
        config_values=json.dumps(parameters.flat(config, SWEEP_POINT_KEYS), sort_keys=True),
    shell:
        logged(
            "python -m mems_accel.pipeline.warm mems_accel.pipeline.sweep_point"
            " --k {wildcards.k} --c {wildcards.c} --F {wildcards.F} --params {params.config_values:q}"
            " --numeric {input.numeric} --out {output}"
        )
