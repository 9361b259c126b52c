# Dual-axis maximum linear operating frequency: one job per (k, c) grid point, gathered by the
# sweep notebook. `sweep.size: large` in the config enlarges the grid; profiles/ has the
# settings to run the points on a cluster.


rule sweep_point:
    input:
        numeric=str(paths.RESULTS / "dual_axis_derivation" / "numeric.json"),
        code=code(paths.PACKAGE / "pipeline" / "sweep_point.py"),
    output:
        str(paths.sweep_point("{k}", "{c}")),
    params:
        spec=json.dumps(config["sweep"], sort_keys=True),
    log:
        "logs/sweep/k{k}_c{c}.log",
    benchmark:
        "benchmarks/sweep/k{k}_c{c}.tsv"
    resources:
        runtime=10,
    shell:
        "python -m mems_accel.pipeline.sweep_point --k {wildcards.k} --c {wildcards.c}"
        " --spec {params.spec:q} --numeric {input.numeric} --out {output} 2> >(tee {log} >&2)"
