"""Shared fixtures: a random generator, a bundle maker and a CLI runner."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bundle_factory import make_bundle, random_clips

PACKAGE_ROOT = Path(__file__).resolve().parents[1]
REPO_ROOT = Path(__file__).resolve().parents[3]  # tests -> python -> Tools~ -> repo


def doc_files(root: Path = REPO_ROOT):
    """The docs the docs tests read: README.md, the manual (every language) and the samples' docs."""
    files = [root / "README.md"] if (root / "README.md").is_file() else []
    for folder in ("Documentation~", "Samples~"):
        files += sorted((root / folder).rglob("*.md"))
    return files


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


@pytest.fixture
def bundle(tmp_path, rng):
    """make(precision=..., layout=..., **kw) -> FakeBundle of random clips."""
    def make(precision="rgb24", layout="per-clip", clips=None, folder="Test", **kw):
        clips = random_clips(rng) if clips is None else clips
        return make_bundle(tmp_path / folder, clips, precision, layout, **kw)
    return make


@pytest.fixture
def run_cli():
    """run_cli(*args, command=None) -> CompletedProcess of `python -m gpuanim`."""
    def run(*args, command=None):
        command = command or [sys.executable, "-m", "gpuanim"]
        env = dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT))
        return subprocess.run(command + [str(a) for a in args], capture_output=True,
                              text=True, env=env, timeout=120)
    return run


# Figures tests measure (variant counts, errors) for the closing summary of the run.
MEASUREMENTS = []


def pytest_terminal_summary(terminalreporter):
    if MEASUREMENTS:
        terminalreporter.section("measured")
        for line in MEASUREMENTS:
            terminalreporter.write_line(line)
