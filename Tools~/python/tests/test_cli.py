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


# Each kind of unusable input, and words its one line must hold.
UNUSABLE = {"truncated_png": "PNG is damaged or truncated", "corrupt_png": "damaged or truncated",
            "missing_map": "map file of \"Test_Run_AnimMap_RGB24\" is missing",
            "malformed_json": "not valid JSON", "wrong_format": "\"format\": \"gpuanim-bundle\"",
            "wrong_vertex_count": "has 36 vertices, but manifest.json says vertexCount 37",
            "missing_reference": "reference folder of clip \"Walk\" is missing"}


def test_table(bundle, run_cli):
    fake = bundle("rgb24-axis", "atlas", max_width=16)
    result = run_cli(fake.path)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith(f"bundle Test ({fake.path}): precision rgb24-axis, "
                               "layout atlas")
    assert lines[1].split() == ["clip", "frames", "max", "error", "mean", "error", "max",
                                "steps", "bound", "result", "cause"]
    assert lines[2].split()[:2] == ["Walk", "5"] and lines[2].endswith("PASS")
    assert lines[3].split()[:2] == ["Run", "3"] and lines[3].endswith("PASS")
    assert lines[4].startswith("PASS: 2 of 2 clip(s)")
    assert lines[-1] == "1 bundle: 1 passed, 0 failed, 0 unusable"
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
    assert UNUSABLE[kind] in result.stderr, result.stderr
    assert "Traceback" not in result.stderr
    assert result.stdout == "1 bundle: 0 passed, 0 failed, 1 unusable\n"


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
                            "here, nor in any folder below; pass a bundle folder or a folder " \
                            "of bundles\n"


def _folder_of_bundles(tmp_path, rng):
    """root/ with good bundles at two depths, one with an sRGB map, and things to skip."""
    from bundle_factory import make_bundle, random_clips
    import breakers
    root = tmp_path / "root"
    make_bundle(root / "effects" / "a", random_clips(rng), "rgb24")
    make_bundle(root / "effects" / "deeper" / "b", random_clips(rng), "half")
    breakers.srgb_map(make_bundle(root / "c", random_clips(rng), "rgb24-axis"))
    (root / "notes").mkdir()
    (root / "notes" / "readme.txt").write_text("not a bundle")
    make_bundle(root / ".cache" / "old", random_clips(rng), "rgb24")  # hidden: skipped
    return root


def test_folder_of_bundles_ends_with_a_summary(tmp_path, rng, capsys):
    from gpuanim.__main__ import main
    root = _folder_of_bundles(tmp_path, rng)
    assert main([str(root)]) == 1
    out = capsys.readouterr()
    lines = out.out.splitlines()
    assert lines[-1] == "3 bundles: 2 passed, 1 failed, 0 unusable"
    headers = [line for line in lines if line.startswith("bundle ")]
    assert [h.split("(")[1].split(")")[0] for h in headers] == \
        [str(root / "c"), str(root / "effects" / "a"), str(root / "effects" / "deeper" / "b")]
    assert "likely cause: map decoded as sRGB" in out.out and out.err == ""
    assert main([str(root), "--quiet"]) == 1
    quiet = capsys.readouterr().out.splitlines()
    assert quiet[-3:] == [f"PASS Test ({root / 'effects' / 'a'})",
                          f"PASS Test ({root / 'effects' / 'deeper' / 'b'})",
                          "3 bundles: 2 passed, 1 failed, 0 unusable"]


def test_unusable_bundle_in_a_folder(tmp_path, rng, capsys):
    from gpuanim.__main__ import main
    root = _folder_of_bundles(tmp_path, rng)
    (root / "effects" / "a" / "manifest.json").write_text("{")
    assert main([str(root), "--json"]) == 2
    out = capsys.readouterr()
    document = json.loads(out.out)
    assert document["summary"] == {"passed": 1, "failed": 1, "unusable": 1}
    assert out.err.count("\n") == 1 and \
        out.err.startswith(f"gpuanim-check: error: {root / 'effects' / 'a' / 'manifest.json'}: ")
    statuses = [b["status"] for b in document["bundles"]]
    assert statuses == ["failed", "unusable", "passed"]
    (cause,) = document["bundles"][0]["diagnoses"]
    assert cause["cause"] == "srgb" and cause["clips"] == ["Walk", "Run"]


def test_folder_without_bundles(tmp_path, capsys):
    from gpuanim.__main__ import main
    (tmp_path / "empty" / "sub").mkdir(parents=True)
    assert main([str(tmp_path / "empty")]) == 2
    out = capsys.readouterr()
    assert out.err == f"gpuanim-check: error: {tmp_path / 'empty' / 'manifest.json'}: no " \
                      "manifest.json here, nor in any folder below; pass a bundle folder or a " \
                      "folder of bundles\n"
    assert out.out == "1 bundle: 0 passed, 0 failed, 1 unusable\n"


def test_report_folder(tmp_path, rng, run_cli):
    root = _folder_of_bundles(tmp_path, rng)
    result = run_cli(root, "--report", tmp_path / "report", "--json")
    assert result.returncode == 1, result.stderr
    document = json.loads(result.stdout)
    pictures = [p for b in document["bundles"] for p in b["pictures"]]
    assert len(pictures) == 3 * 5 and "c/silhouettes.png" in pictures  # 2 clips, 2 maps, 1 sheet
    for p in pictures:
        assert (tmp_path / "report" / p).stat().st_size > 2000, p
    index = (tmp_path / "report" / "index.html").read_text()
    assert "likely cause: map decoded as sRGB" in index and "c/heatmap_" in index
    assert "3 bundles: 2 passed, 1 failed, 0 unusable" in index
    result = run_cli(root / "c", "--report", "/proc/gpuanim-no-report-here")
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert result.stderr.startswith("gpuanim-check: error: /proc/gpuanim-no-report-here: ")


def test_closed_stdout_is_no_traceback(bundle):
    """`gpuanim-check ... | head`: the reader of stdout has gone; no BrokenPipeError trace."""
    import os
    import subprocess
    fake = bundle("rgb24")
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1]))
    read, write = os.pipe()
    os.close(read)  # before the command writes a byte: its first write breaks the pipe
    try:
        result = subprocess.run([sys.executable, "-m", "gpuanim", str(fake.path)], stdout=write,
                                stderr=subprocess.PIPE, text=True, env=env, timeout=120)
    finally:
        os.close(write)
    assert result.returncode == 2
    assert result.stderr == "", result.stderr


def test_help_names_the_exit_codes(run_cli):
    result = run_cli("--help")
    assert result.returncode == 0
    assert "Exit status: 0 every bundle passes, 1 some bundle fails a check, 2" in \
        " ".join(result.stdout.split())
    assert "GPUANIM_DEBUG=1" in result.stdout
