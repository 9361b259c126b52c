# Linear operating range of the single-axis accelerometer: the exact gamma_max against the
# series bound, verified numerically; the notebook fails the build if a check disagrees.

rule linearity:
    input:
        **nb_input("linearity"),
    output:
        **nb_output("linearity"),
    params:
        name="linearity",
        spec=nb_spec("linearity"),
    log:
        "logs/notebooks/linearity.log",
    benchmark:
        "benchmarks/linearity.tsv"
    shell:
        NOTEBOOK_SHELL
