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

# Validate before any job runs.  The file is config/config.yaml, or the one named with
# `--config config=PATH` (read here, so a YAML error names its line), or `--configfile PATH`;
# other `--config` values override single keys, e.g. --config sweep='{size: large}'.
try:
    if workflow.overwrite_configfiles:
        _source, _raw = ", ".join(map(str, workflow.overwrite_configfiles)), dict(config)
    else:
        _overrides = dict(config)
        _source = str(_overrides.pop("config", rel(paths.CONFIG)))
        _raw = mconfig.merge(mconfig.read_yaml(_source), mconfig.typed(_overrides))
    _checked = mconfig.validate(_raw, source=_source)
except mconfig.ConfigError as err:
    raise WorkflowError(str(err)) from None
config.clear()
config.update(_checked)


def nb_input(name):
    """Notebook source, its package modules and the files it reads.

    An input without a suffix is a folder of files that the configuration decides; for the
    sweep, the one file per grid point.
    """
    io = NOTEBOOK_IO[name]
    code = [rel(paths.PACKAGE / m) for m in (*paths.COMMON_CODE, *io.code)]
    files = {k: rel(v) for k, v in io.input.items() if v.suffix}
    if name == "sweep":
        files["points"] = [rel(paths.sweep_point(k, c)) for k, c in paths.sweep_grid(config["sweep"])]
    return {"notebook": rel(io.source), "code": code, **files}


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


_BUILD_LOCK = []  # holds the open lock file for the life of the build


onstart:
    # One build at a time in this folder. flock is released by the kernel when the process
    # ends, however it ends, so a killed build never blocks the next one.
    import fcntl

    lock_path = paths.ROOT / ".snakemake" / "build.lock"
    lock_path.parent.mkdir(exist_ok=True)
    handle = open(lock_path, "w")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise WorkflowError(f"another build is running in {paths.ROOT} (it holds {lock_path})") from None
    _BUILD_LOCK.append(handle)
