# The report: resolve equations, numbers and figures into paper/report.md, then PDF and HTML.


rule report:
    input:
        source="paper/report.md",
        template="paper/template.typ",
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
        PYTHON + " -m mems_accel.report {input.source} --pdf {output.pdf} --html {output.html} 2> >(tee {log} >&2)"
