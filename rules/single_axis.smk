# Single-axis accelerometer: derivation, sinusoidal and polynomial forcing, schematic.
# Each step is a notebook; NOTEBOOK_IO in mems_accel.paths says what it reads and writes.

for _name in ("single_axis_derivation", "single_axis_sinusoidal", "single_axis_polynomial", "schematics"):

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
