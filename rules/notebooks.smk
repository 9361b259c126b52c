# One rule per notebook, named after it: single axis (derivation, sinusoidal, polynomial),
# linearity, dual axis (derivation, simulation, animation), the realistic device, the errata,
# the workflow graph, the sweep's gathering step and the model drawings.
# mems_accel.paths.NOTEBOOK_IO says what each reads and writes and which config it uses,
# so a notebook opened by hand gets the same paths and parameters.

for _name in NOTEBOOK_IO:

    rule:
        name:
            _name
        input:
            **nb_input(_name),
        output:
            **nb_output(_name),
        params:
            name=_name,
            spec=nb_spec(_name),
        log:
            f"logs/notebooks/{_name}.log",
        benchmark:
            f"benchmarks/{_name}.tsv"
        shell:
            NOTEBOOK_SHELL
