# Shared helpers: configuration check, notebook steps and paths from mems_accel.paths.
import json
import os
import sys

from snakemake.exceptions import WorkflowError

from mems_accel import config as mconfig
from mems_accel import paths
from mems_accel.paths import NOTEBOOK_IO, rel

# Jobs run `python` from the environment Snakemake itself runs in, activated or not.
envvars:
    "PATH",


os.environ["PATH"] = os.pathsep.join([os.path.dirname(sys.executable), os.environ.get("PATH", "")])

# Validate before any job runs.  Another configuration file is chosen with
# `--config config=PATH` (read here, so a YAML error names its line) or `--configfile PATH`.
try:
    if "config" in config:
        _source = str(config["config"])
        _raw = mconfig.read_yaml(_source)
    else:
        _source = ", ".join(map(str, workflow.overwrite_configfiles)) or rel(paths.CONFIG)
        _raw = config or mconfig.read_yaml(paths.CONFIG)
    _checked = mconfig.validate(_raw, source=_source)
except mconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None
config.clear()
config.update(_checked)


def nb_input(name):
    """Notebook source, its package modules and the files it reads."""
    io = NOTEBOOK_IO[name]
    code = [rel(paths.PACKAGE / m) for m in (*paths.COMMON_CODE, *io.code)]
    return {"notebook": rel(io.source), "code": code, **{k: rel(v) for k, v in io.input.items()}}


def nb_output(name):
    """The files a notebook writes, plus the executed notebook and its HTML."""
    io = NOTEBOOK_IO[name]
    files = {k: rel(v) for k, v in io.output.items()}
    return {**files, "ipynb": rel(io.executed), "html": rel(io.html)}


def nb_spec(name):
    """What the notebook receives: its config sections and absolute input/output paths."""
    io = NOTEBOOK_IO[name]
    spec = {
        "params": {section: config[section] for section in io.config},
        "inputs": {k: str(v) for k, v in io.input.items()},
        "outputs": {k: str(v) for k, v in io.output.items()},
    }
    return json.dumps(spec, sort_keys=True)


NOTEBOOK_SHELL = "python -m mems_accel.notebook {params.name} --spec {params.spec:q} 2> >(tee {log} >&2)"

