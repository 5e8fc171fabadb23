"""The gpuanim-check command: output, --json, exit codes, one-line errors."""

import json
import shutil
import sys
from pathlib import Path

import pytest

INSTALLED = Path(sys.executable).parent / "gpuanim-check"


def _break(kind):
    """An edit that makes a bundle unusable, and the file the error must name."""
    def truncated_png(b):
        path = next(b.path.glob("*Walk*.png"))
        path.write_bytes(path.read_bytes()[:60])
        return path

    def corrupt_png(b):
        path = next(b.path.glob("*Walk*.png"))
        data = bytearray(path.read_bytes())
        data[data.index(b"IDAT") + 6] ^= 0xFF
        path.write_bytes(bytes(data))
        return path

    def missing_map(b):
        path = next(b.path.glob("*Run*.png"))
        path.unlink()
        return path

    def malformed_json(b):
        b.manifest_path.write_text(b.manifest_path.read_text()[:-5])
        return b.manifest_path

    def wrong_format(b):
        b.edit_manifest(lambda d: d.update(format="gpuanim"))
        return b.manifest_path

    def wrong_vertex_count(b):
        path = b.path / "reference" / "Run" / "0002.obj"
        path.write_text("".join(path.read_text().splitlines(True)[1:]))
        return path

    def missing_reference(b):
        shutil.rmtree(b.path / "reference" / "Walk")
        return b.path / "reference" / "Walk"

    return locals()[kind]


UNUSABLE = ["truncated_png", "corrupt_png", "missing_map", "malformed_json", "wrong_format",
            "wrong_vertex_count", "missing_reference"]


def test_table(bundle, run_cli):
    fake = bundle("rgb24-axis", "atlas", max_width=16)
    result = run_cli(fake.path)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith(f"bundle Test ({fake.path}): precision rgb24-axis, "
                               "layout atlas")
    assert lines[1].split() == ["clip", "frames", "max", "error", "mean", "error", "max",
                                "steps", "bound", "result"]
    assert lines[2].split()[:2] == ["Walk", "5"] and lines[2].endswith("PASS")
    assert lines[3].split()[:2] == ["Run", "3"] and lines[3].endswith("PASS")
    assert lines[4].startswith("PASS: 2 of 2 clip(s)")
    assert result.stderr == ""


def test_json(bundle, run_cli):
    fake = bundle("half", folder="A")
    other = bundle("rgb24x2", folder="B")
    result = run_cli(fake.path, other.manifest_path, "--json")
    assert result.returncode == 0, result.stderr
    document = json.loads(result.stdout)
    assert document["passed"] is True and document["tool"] == "gpuanim-check"
    first, second = document["bundles"]
    assert (first["precision"], second["precision"]) == ("half", "rgb24x2")
    walk = first["clips"][0]
    assert walk["name"] == "Walk" and walk["frames"] == 5 and walk["passed"] is True
    assert len(walk["maxError"]) == 3 and len(walk["frameMaxError"]) == 5
    assert 0 < walk["maxSteps"] <= 0.5 and walk["bound"] > max(walk["maxError"]) / 2


def test_failed_check_exits_1(bundle, run_cli):
    fake = bundle("rgb24")
    fake.edit_manifest(lambda d: d["samplerParams"].update(
        scale=[s * 1.05 for s in d["samplerParams"]["scale"]]))
    result = run_cli(fake.path)
    assert result.returncode == 1, result.stderr
    assert "FAIL" in result.stdout.splitlines()[2] and result.stdout.count("FAIL") == 3
    result = run_cli(fake.path, "--json")
    assert result.returncode == 1 and json.loads(result.stdout)["passed"] is False


@pytest.mark.parametrize("kind", UNUSABLE)
def test_unusable_input_exits_2_with_one_line(bundle, run_cli, kind):
    fake = bundle("rgb24")
    path = _break(kind)(fake)
    result = run_cli(fake.path)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1, result.stderr
    assert result.stderr.startswith(f"gpuanim-check: error: {path}: ")
    assert "Traceback" not in result.stderr and result.stdout == ""


def test_worst_status_wins(bundle, run_cli, tmp_path):
    good, bad = bundle("rgb24", folder="good"), bundle("rgb24", folder="bad")
    bad.manifest_path.write_text("{")
    result = run_cli(bad.path, good.path)
    assert result.returncode == 2 and result.stdout.startswith("bundle Test")
    result = run_cli(tmp_path / "nothing", "--json")
    assert result.returncode == 2 and "error" in json.loads(result.stdout)["bundles"][0]
    assert result.stderr.count("\n") == 1


@pytest.mark.parametrize("args", [[], ["--bogus", "x"]])
def test_usage_error_exits_2(run_cli, args):
    result = run_cli(*args)
    assert result.returncode == 2 and "usage: gpuanim-check" in result.stderr


@pytest.mark.skipif(not INSTALLED.exists(), reason=f"gpuanim-check is not installed "
                                                   f"beside {sys.executable}")
def test_installed_script(bundle, run_cli):
    fake = bundle("rgb24x2", "atlas", max_width=8)
    result = run_cli(fake.path, command=[str(INSTALLED)])
    assert result.returncode == 0, result.stderr
    assert "precision rgb24x2, layout atlas" in result.stdout
    fake.manifest_path.unlink()
    result = run_cli(fake.path, command=[str(INSTALLED)])
    assert result.returncode == 2
    assert result.stderr == f"gpuanim-check: error: {fake.manifest_path}: no manifest.json " \
                            "here; is this a bundle folder?\n"
