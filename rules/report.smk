# The report: resolve equations, numbers and figures into paper/report.md, then PDF and HTML.


rule report:
    input:
        source="paper/report.md",
        template="paper/template.typ",
        css="paper/report.css",
        code=rel(paths.PACKAGE / "report.py"),
        results=[v for name, io in NOTEBOOK_IO.items() for v in nb_output(name).values()
                 if v.endswith((".json", ".png", ".csv"))],
    output:
        pdf="paper/report.pdf",
        html="paper/report.html",
    log:
        "logs/report.log",
    benchmark:
        "benchmarks/report.tsv"
    shell:
        "python -m mems_accel.report {input.source} --pdf {output.pdf} --html {output.html} 2> >(tee {log} >&2)"


rule rulegraph:
    # The workflow's own dependency graph, as Graphviz text (drawn by a notebook, no Graphviz).
    input:
        "Snakefile",
        "rules/common.smk",
        "rules/notebooks.smk",
        "rules/report.smk",
        rel(paths.PACKAGE / "paths.py"),
        rel(paths.PACKAGE / "dag.py"),
    output:
        rel(paths.RESULTS / "workflow" / "rulegraph.dot"),
    log:
        "logs/rulegraph.log",
    shell:
        "python -m snakemake --rulegraph --nolock --quiet all 2> >(tee {log} >&2) | python -m mems_accel.dag > {output}"
