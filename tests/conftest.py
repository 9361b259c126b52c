"""Shared fixtures: the project root and a runner for workflow commands."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def run(cmd, cwd=ROOT, check=False, timeout=600, env=None):
    """Run `cmd` and return the CompletedProcess with text output."""
    full_env = {**os.environ, **(env or {})}
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout,
                          check=check, env=full_env)


@pytest.fixture
def root():
    return ROOT
