"""The workflow as a user runs it: bad configs stop it early, a built tree has nothing to do."""


import pytest
import yaml

from conftest import ROOT, SNAKEMAKE, run


def test_bad_config_stops_before_any_job_and_names_the_key(tmp_path):
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    cfg["single_axis"]["m"] = -1.0
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    proc = run([*SNAKEMAKE, "--cores", "1", "--configfile", str(bad), "--dry-run"])
    assert proc.returncode != 0
    assert "`single_axis.m`" in proc.stderr + proc.stdout
    assert "localrule" not in proc.stdout and "Job stats" not in proc.stdout


def test_yaml_syntax_error_in_config_stops_the_workflow(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("single_axis:\n  m: [1.0\n")
    proc = run([*SNAKEMAKE, "--cores", "1", "--config", f"config={bad}", "--dry-run"])
    assert proc.returncode != 0
    assert "bad.yaml is not valid YAML" in proc.stderr + proc.stdout
    assert "line 2" in proc.stderr + proc.stdout


def test_lint_finds_nothing_but_the_missing_conda_environments():
    """The one lint left is by design: the project installs with pip, not conda."""
    proc = run([*SNAKEMAKE, "--lint"])
    text = proc.stdout + proc.stderr
    found = {line.strip() for line in text.splitlines() if line.startswith("    * ")}
    assert found <= {"* Specify a conda environment or container for each rule.:"}, found


@pytest.mark.slow
def test_built_tree_has_nothing_to_do():
    """After the README's build command, a second run has nothing to do."""
    if not (ROOT / "paper" / "report.pdf").exists() or not (ROOT / ".snakemake").exists():
        pytest.fail("build the report first with the README's setup command")
    proc = run([*SNAKEMAKE, "--cores", "1", "--dry-run"])
    assert proc.returncode == 0, proc.stderr
    assert "Nothing to be done" in proc.stdout + proc.stderr


@pytest.mark.slow
def test_changing_one_parameter_reruns_only_what_depends_on_it():
    """A new verification tolerance reruns the linearity step and what reads its results."""
    if not (ROOT / ".snakemake").exists():
        pytest.fail("build the report first with the README's setup command")
    proc = run([*SNAKEMAKE, "--cores", "1", "--dry-run", "--config", "linearity={rtol: 2.0e-9}"])
    assert proc.returncode == 0, proc.stderr
    table = proc.stdout.split("Job stats:")[1].split("total")[0]
    jobs = {line.split()[0] for line in table.splitlines()
            if line.strip() and not line.startswith(("job", "-"))}
    assert jobs == {"linearity", "errata", "report", "all"}, jobs


def test_a_second_build_in_the_same_folder_is_refused_while_the_first_runs(tmp_path):
    """The build lock is an flock: held while a build runs, gone when its process ends."""
    import fcntl

    from mems_accel import manifest

    manifest.project_copy(tmp_path)
    env = manifest.env_for(tmp_path)
    target = [*SNAKEMAKE, "--cores", "1", "results/workflow/rulegraph.dot"]
    (tmp_path / ".snakemake").mkdir()
    with open(tmp_path / ".snakemake" / "build.lock", "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)  # a build in progress
        blocked = run(target, cwd=tmp_path, env=env)
    assert blocked.returncode != 0
    assert "another build is running" in blocked.stdout + blocked.stderr
    assert not (tmp_path / "results" / "workflow" / "rulegraph.dot").exists()
    freed = run(target, cwd=tmp_path, env=env)  # the holder is gone: the build goes ahead
    assert freed.returncode == 0, freed.stderr[-2000:]
    assert "digraph" in (tmp_path / "results" / "workflow" / "rulegraph.dot").read_text()


def test_dag_is_rendered_without_graphviz():
    proc = run([*SNAKEMAKE, "--dag", "--cores", "1"])
    assert proc.returncode == 0 and "digraph" in proc.stdout
