"""The bench's table: what it reports from given timings (the timings themselves are not tested)."""

from conftest import ROOT, readme_blocks
from mems_accel.pipeline import bench

RHS = {"generated": [2e-6], "numpy": [1e-6]}  # per call [s]
SOLVES = {"generated": [0.2], "numpy": [0.1]}
ERRORS = {"generated": 1e-9, "numpy": 1e-9}


def _table(cold, cold_off, edits=None):
    found = bench.Builds(cold=cold, cold_off=cold_off, noop=[1.0], edits=edits or {})
    return bench.table(found, [2.0], [1.0], (RHS, SOLVES, ERRORS))


def test_the_cold_build_with_warm_starts_is_set_against_it_with_them_off():
    # Medians 30 s (warm) and 45 s (off, the even count's mean of the middle two): 1.5 times.
    text = _table([30.0, 28.0, 35.0], [44.0, 46.0, 40.0, 50.0])
    lines = text.splitlines()
    assert "| warm starts (jobs forked from the fork server) | 30.00 | 28.00–35.00 |" in lines
    assert f"| {bench.WARM_OFF} | 45.00 | 40.00–50.00 |" in lines
    assert "| off ÷ warm (medians) | 1.50 | |" in lines


def test_without_both_kinds_of_cold_build_there_is_no_ratio():
    for cold, cold_off in (([30.0], []), ([], [45.0]), ([], [])):
        assert "off ÷ warm" not in _table(cold, cold_off)


def test_an_inner_loop_edit_is_set_against_the_cold_build_with_the_rules_it_ran():
    edits = {"one key": {"seconds": [6.0, 9.0, 7.0], "ran": ["a_step", "report"]}}
    text = _table([30.0, 28.0, 35.0], [], edits)
    # median 7 s against the cold build's 30 s
    assert "| one key | 7.00 | 0.23 | ≤ 0.35 | a_step, report |" in text.splitlines()


def test_the_rules_a_run_ran_are_read_from_its_job_table():
    output = (
        "Job stats:\njob     count\n------  -----\nreport      1\npublish_report  2\n"
        "all 1\ntotal 4\n\nSelect jobs"
    )
    assert bench._ran(output) == ["publish_report", "report"]
    assert bench._ran("Nothing to be done.") == []


def test_a_rewrite_keeps_the_hand_written_history(tmp_path):
    path = tmp_path / "benchmarks.md"
    assert bench.kept_history(path) == ""  # no file yet
    path.write_text("# Benchmarks\n\n| old | table |\n\n## History\n\n- a measurement\n")
    assert bench.kept_history(path) == "\n## History\n\n- a measurement\n"
    path.write_text("# Benchmarks\n\n| a table without history |\n")
    assert bench.kept_history(path) == ""


def test_the_test_suites_are_set_against_their_budgets_only_when_timed():
    assert "test suite" not in _table([30.0], [])
    found = bench.Builds(suites={"full suite": [300.0, 280.0, 290.0], "quick suite": [31.0]})
    lines = bench.table(found, [2.0], [1.0], (RHS, SOLVES, ERRORS)).splitlines()
    assert "| full suite: `pytest -n auto` | 290.00 | 280.00–300.00 | < 125 |" in lines
    assert '| quick suite: `pytest -m "not slow" -n auto` | 31.00 | 31.00–31.00 | ≤ 30 |' in lines


def test_the_suites_timed_are_the_readmes_test_commands_with_the_budgets_it_states():
    readme = (ROOT / "README.md").read_text()
    lines = {line for block in readme_blocks("sh") for line in block.split("\n")}
    said = " ".join(readme.split("## Benchmarks")[1].split("## ")[0].split())
    words = {"<": "under", "≤": "at most"}
    for command, relation, target in bench.SUITES.values():
        assert f".venv/bin/{command}" in lines, command
        assert f"{words[relation]} {target:g} s" in said, (relation, target)
