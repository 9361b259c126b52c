# The report: resolve equations, numbers and figures of paper/report.md, then PDF and HTML
# (staged; rules/publish.smk copies them into paper/).
# It also writes each figure's caption for Snakemake's own report (snakemake --report).


rule report:
    input:
        source=source(paths.REPORT_SOURCE),
        template=source(paths.REPORT_TEMPLATE),
        css=source(paths.REPORT_CSS),
        bibliography=source(paths.REFERENCES),
        csl=source(paths.CSL),
        code=code(paths.PACKAGE / "pipeline" / "report.py"),
        results=[
            v
            for name in STEPS
            for v in nb_output(name).values()
            if v.endswith((".json", ".csv")) and not paths.is_committed(v)
        ],
        figures=[str(paths.staged(f)) for f in figure_files()],
    output:
        pdf=str(paths.staged(paths.REPORT_PDF)),
        html=str(paths.staged(paths.REPORT_HTML)),
        captions=[
            str(paths.RESULTS / "report" / "captions" / f"{Path(f).stem}.rst")
            for step in STEPS.values()
            for f in step.figures().values()
        ],
    log:
        "logs/report.log",
    benchmark:
        "benchmarks/report.tsv"
    shell:
        logged(
            "python -m mems_accel.pipeline.warm mems_accel.pipeline.report {input.source}"
            " --template {input.template} --css {input.css} --bibliography {input.bibliography} --results {input.results} {input.figures} --pdf {output.pdf} --html {output.html}"
            " --captions {output.captions}"
        )


rule rulegraph:
    # The workflow's own dependency graph, as Graphviz text (drawn by a notebook, no Graphviz).
    input:
        snakefile=source("Snakefile"),
        rules=[
            source(f"rules/{name}")
            for name in sorted(os.listdir(CHECKOUT / "rules"))
            if name.endswith(".smk")
        ],
        code=code(
            "Snakefile",
            *[f"rules/{n}" for n in sorted(os.listdir(CHECKOUT / "rules")) if n.endswith(".smk")],
            paths.PACKAGE / "figures" / "dag.py",
        ),
    output:
        str(paths.RESULTS / "workflow" / "rulegraph.dot"),
    log:
        "logs/rulegraph.log",
    # Early, after the dual-axis derivation (mems_accel.pipeline.steps.priority): its Snakemake
    # needs no fork server, so it runs while the fork server starts.
    priority: 10
    # Both ends of the pipe log to the job's log.
    shell:
        logged(
            "(python -m snakemake -s {input.snakefile} --rulegraph --nolock --quiet all"
            " | python -m mems_accel.pipeline.warm mems_accel.figures.dag > {output})"
        )
