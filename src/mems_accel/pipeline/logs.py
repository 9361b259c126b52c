"""How a job's standard error reaches its log as well as the terminal."""


def logged(command):
    """The shell `command` with its standard error copied into the job's log (``{log}``, which
    Snakemake fills in), as a pipeline: bash waits for every part of a pipeline, so the log is
    whole when the job ends, before Snakemake shows a failed job's log.  A process
    substitution, ``2> >(tee ...)``, is not waited for: its tee could still be writing."""
    return "{{ " + command + " 2>&1 1>&3 | tee {log} >&2; }} 3>&1"
