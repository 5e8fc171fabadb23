"""gpuanim-check on bad input: the cases of the bad-input review (section 2).

Each case breaks a fresh bundle in its own folder, runs the command, and
checks its exit status, its one-line message (``gpuanim-check: error: FILE:
...``, no traceback) and that no file was added, removed or changed, except
under ``--report``.
"""

import base64
import errno
import hashlib
import json
import os
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Optional

import numpy as np
import pytest
from PIL import Image

from bundle_factory import make_bundle, random_clips
from gpuanim.__main__ import main

CONTRACT = Path(__file__).resolve().parents[2] / "testcases" / "obj-frames.json"
WALK_PNG, RUN_PNG = "Test_Walk_AnimMap_RGB24.png", "Test_Run_AnimMap_RGB24.png"


@dataclass
class Case:
    """What one run must give.

    ``error`` is the start of the line after ``gpuanim-check: error: `` (None:
    no error line); ``says`` are words it (or stdout, when there is no error)
    must hold; ``report`` is the --report folder, the only place that may change.
    """

    args: List[str]
    code: int
    error: Optional[str] = None
    says: List[str] = field(default_factory=list)
    stdout: List[str] = field(default_factory=list)
    report: Optional[Path] = None


def snapshot(root: Path) -> dict:
    """Every file, folder and link under root: relative path -> its content or target."""
    found = {}
    for folder, folders, files in os.walk(root):
        for name in folders + files:
            path = Path(folder) / name
            key = path.relative_to(root).as_posix()
            if path.is_symlink():
                found[key] = ("link", os.readlink(path))
            elif path.is_dir():
                found[key] = ("folder", path.stat().st_mtime_ns)
            else:
                found[key] = ("file", hashlib.sha256(path.read_bytes()).hexdigest(),
                              path.stat().st_mtime_ns)
    return found


def _within(key: str, report: Optional[Path], root: Path) -> bool:
    if report is None:
        return False
    rel = report.relative_to(root).as_posix()
    return key == rel or key.startswith(rel + "/")


def _edit(bundle: Path, change) -> None:
    path = bundle / "manifest.json"
    document = json.loads(path.read_text())
    change(document)
    path.write_text(json.dumps(document, indent=1))


def _frame_text(bundle: Path, clip: str, frame: int) -> str:
    return (bundle / "reference" / clip / f"{frame:04d}.obj").read_text()


def _move_out(path: Path, outside: Path) -> Path:
    """Move path to outside and leave a link to it behind."""
    shutil.move(str(path), str(outside))
    path.symlink_to(outside, target_is_directory=outside.is_dir())
    return path


# Each case: a function (bundle folder, scratch folder) -> Case. The bundle is
# rgb24, per-clip, clips Walk (5 frames, map 0) and Run (3 frames, map 1), 37 vertices.

def mp01_map_up_and_out(b, tmp):
    _edit(b, lambda d: d["maps"][0].update(files=["../../../../../../etc/passwd"]))
    return Case([b], 2, f"{b / 'manifest.json'}: maps[0].files[0] is "
                        '"../../../../../../etc/passwd", which goes up out of the bundle folder')


def mp02_map_absolute(b, tmp):
    _edit(b, lambda d: d["maps"][0].update(files=["/etc/passwd"]))
    return Case([b], 2, f'{b / "manifest.json"}: maps[0].files[0] is "/etc/passwd", an '
                        "absolute path")


def mp03_manifest_only_pointing_at_a_sibling(b, tmp):
    sibling = tmp / "sibling"
    shutil.copytree(b, sibling)
    for item in list(b.iterdir()):
        if item.name != "manifest.json":
            shutil.rmtree(item) if item.is_dir() else item.unlink()

    def point(d):
        for m in d["maps"]:
            m["files"] = [f"../sibling/{f}" for f in m["files"]]
        for c in d["clips"]:
            c["reference"] = f"../sibling/{c['reference']}"
    _edit(b, point)
    return Case([b], 2, f'{b / "manifest.json"}: maps[0].files[0] is '
                        f'"../sibling/{WALK_PNG}", which goes up out of the bundle folder')


def mp04_reference_up_and_out(b, tmp):
    _edit(b, lambda d: d["clips"][1].update(reference="../../../../etc"))
    return Case([b], 2, f'{b / "manifest.json"}: clips[1].reference is "../../../../etc", which '
                        "goes up out of the bundle folder")


def mp05_reference_absolute(b, tmp):
    _edit(b, lambda d: d["clips"][1].update(reference="/tmp"))
    return Case([b], 2, f'{b / "manifest.json"}: clips[1].reference is "/tmp", an absolute path')


def mp_backslash(b, tmp):
    _edit(b, lambda d: d["clips"][0].update(reference="..\\..\\etc"))
    return Case([b], 2, f'{b / "manifest.json"}: clips[0].reference is "..\\\\..\\\\etc", which '
                        "holds a backslash")


def mj07_deeply_nested(b, tmp):
    (b / "manifest.json").write_text("[" * 200000 + "]" * 200000)
    return Case([b], 2, f"{b / 'manifest.json'}: nested too deeply to be a bundle manifest")


def mj08_manifest_is_a_folder(b, tmp):
    (b / "manifest.json").unlink()
    (b / "manifest.json").mkdir()
    return Case([b], 2, f"{b / 'manifest.json'}: is a folder, not a file")


def mj10_png_given_as_the_bundle(b, tmp):
    return Case([b / WALK_PNG], 2, f"{b / WALK_PNG}: is a file, not a bundle; pass a bundle "
                                   "folder")


def d02_path_that_does_not_exist(b, tmp):
    return Case([tmp / "nope"], 2, f"{tmp / 'nope'}: does not exist")


def p07_palette_png(b, tmp):
    path = b / WALK_PNG
    Image.open(path).convert("P").save(path)
    return Case([b], 2, f"{path}: is an 8-bit palette PNG; maps must be 8-bit RGB or RGBA")


def p14_map_linked_out(b, tmp):
    path = _move_out(b / WALK_PNG, tmp / "outside.png")
    return Case([b], 2, f'{path}: maps[0].files[0] "{WALK_PNG}" leads out of the bundle folder '
                        f"through a link (to {tmp / 'outside.png'})")


def p15_map_linked_to_etc_passwd(b, tmp):
    (b / WALK_PNG).unlink()
    (b / WALK_PNG).symlink_to("/etc/passwd")
    return Case([b], 2, f'{b / WALK_PNG}: maps[0].files[0] "{WALK_PNG}" leads out of the bundle '
                        "folder through a link (to /etc/passwd)")


def p16_dangling_link(b, tmp):
    (b / WALK_PNG).unlink()
    (b / WALK_PNG).symlink_to("gone.png")
    return Case([b], 2, f'{b / WALK_PNG}: map file of "Test_Walk_AnimMap_RGB24" is missing')


def p17_map_is_a_folder(b, tmp):
    (b / WALK_PNG).unlink()
    (b / WALK_PNG).mkdir()
    return Case([b], 2, f'{b / WALK_PNG}: map file of "Test_Walk_AnimMap_RGB24" is a folder, '
                        "not a file")


def p18_one_texel_off(b, tmp):
    path = b / RUN_PNG
    texels = np.asarray(Image.open(path)).copy()
    height = texels.shape[0]
    row = height - 1 - 2  # texel row 2 (frame 2, one row a frame) is PNG row H - 1 - 2
    texels[row, 7, 1] = (int(texels[row, 7, 1]) + 128) % 256
    Image.fromarray(texels, "RGB").save(path)
    return Case([b], 1, stdout=["FAIL: 1 of 2 clip(s)",
                                "  worst value: clip Run, frame 2, vertex 7, axis y: decoded ",
                                "; reference/Run/0002.obj\n"])


def r06_nan_in_a_frame(b, tmp):
    path = b / "reference" / "Walk" / "0003.obj"
    lines = path.read_text().splitlines(True)
    lines[5] = "v 1 nan 2\n"
    path.write_text("".join(lines))
    return Case([b], 2, f"{path}:6: vertex 5 has the coordinate 'nan', which is not finite; fix "
                        "the mesh or the animation so every position is finite")


def r10_reference_folder_linked_out(b, tmp):
    path = _move_out(b / "reference" / "Run", tmp / "elsewhere")
    return Case([b], 2, f'{path}: clips[1].reference "reference/Run" leads out of the bundle '
                        f"folder through a link (to {tmp / 'elsewhere'})")


def r10_folder_on_the_way_linked_out(b, tmp):
    path = _move_out(b / "reference", tmp / "elsewhere")
    return Case([b], 2, f'{path / "Walk"}: clips[0].reference "reference/Walk" leads out of the '
                        f"bundle folder through a link (to {tmp / 'elsewhere' / 'Walk'})")


def r10_frame_linked_out(b, tmp):
    path = _move_out(b / "reference" / "Walk" / "0001.obj", tmp / "frame.obj")
    return Case([b], 2, f'{path}: clips[0].reference "reference/Walk/0001.obj" leads out of the '
                        "bundle folder through a link")


def r10_links_inside_are_fine(b, tmp):
    os.rename(b / "reference" / "Run", b / "run-frames")
    (b / "reference" / "Run").symlink_to("../run-frames", target_is_directory=True)
    os.rename(b / WALK_PNG, b / "walk.png")
    (b / WALK_PNG).symlink_to("walk.png")
    return Case([b], 0, stdout=["PASS: 2 of 2 clip(s)"])


def r11_frame_is_a_folder(b, tmp):
    path = b / "reference" / "Walk" / "0002.obj"
    path.unlink()
    path.mkdir()
    return Case([b], 2, f"{path}: is a folder, not an OBJ file")


def r12_empty_frame(b, tmp):
    path = b / "reference" / "Walk" / "0002.obj"
    path.write_bytes(b"")
    return Case([b], 2, f"{path}: the file has no vertices ('v' lines); is it an OBJ frame?")


def r13_binary_garbage(b, tmp):
    cases = json.loads(CONTRACT.read_text())["cases"]
    garbage = next(c for c in cases if c["name"] == "binary garbage")["base64"]
    path = b / "reference" / "Walk" / "0002.obj"
    path.write_bytes(base64.b64decode(garbage))
    return Case([b], 2, f"{path}: the file has no vertices ('v' lines); is it an OBJ frame?")


def r13_bad_token(b, tmp):
    path = b / "reference" / "Run" / "0001.obj"
    path.write_text(path.read_text().replace("v ", "v 0x10 ", 1))
    return Case([b], 2, f"{path}:1: cannot read the coordinate '0x10' as a number")


def r14_tabs(b, tmp):
    path = b / "reference" / "Walk" / "0002.obj"
    path.write_text(path.read_text().replace(" ", "\t"))
    return Case([b], 0, stdout=["PASS: 2 of 2 clip(s)"])


def r15_bom(b, tmp):
    path = b / "reference" / "Walk" / "0002.obj"
    path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes())
    return Case([b], 0, stdout=["PASS: 2 of 2 clip(s)"])


def r16_faces_past_the_vertices_and_usemtl(b, tmp):
    path = b / "reference" / "Walk" / "0002.obj"
    path.write_text("mtllib m.mtl\nusemtl skin\n" + path.read_text() + "f 1 2 998\nf 3 4 999\n")
    return Case([b], 0, stdout=["PASS: 2 of 2 clip(s)"])


def rp01_foreign_index(b, tmp):
    rep = tmp / "rep"
    (rep / "b").mkdir(parents=True)
    (rep / "index.html").write_text("<html><body>my own page</body></html>\n")
    (rep / "notes.txt").write_text("notes\n")
    (rep / "b" / "mine.png").write_bytes(b"not really a png")
    return Case([b, "--report", rep], 2, f"{rep / 'index.html'}: was not written by "
                                         "gpuanim-check; nothing was written")


def rp01_index_is_a_link(b, tmp):
    rep = tmp / "rep"
    rep.mkdir()
    (tmp / "page.html").write_text("<html></html>\n")
    (rep / "index.html").symlink_to(tmp / "page.html")
    return Case([b, "--report", rep], 2, f"{rep / 'index.html'}: is not a gpuanim-check report "
                                         "page (it is a link)")


def rp02_report_is_a_file(b, tmp):
    (tmp / "rep").write_text("a file\n")
    return Case([b, "--report", tmp / "rep"], 2, f"{tmp / 'rep'}: cannot write the report here")


def rp07_report_for_an_unusable_bundle(b, tmp):
    (b / "manifest.json").write_text("{")
    return Case([b, "--report", tmp / "rep"], 2, f"{b / 'manifest.json'}: not valid JSON",
                report=tmp / "rep")


CASES = {f.__name__: f for f in [
    mp01_map_up_and_out, mp02_map_absolute, mp03_manifest_only_pointing_at_a_sibling,
    mp04_reference_up_and_out, mp05_reference_absolute, mp_backslash, mj07_deeply_nested,
    mj08_manifest_is_a_folder, mj10_png_given_as_the_bundle, d02_path_that_does_not_exist,
    p07_palette_png, p14_map_linked_out, p15_map_linked_to_etc_passwd, p16_dangling_link,
    p17_map_is_a_folder, p18_one_texel_off, r06_nan_in_a_frame, r10_reference_folder_linked_out,
    r10_folder_on_the_way_linked_out, r10_frame_linked_out, r10_links_inside_are_fine,
    r11_frame_is_a_folder, r12_empty_frame, r13_binary_garbage, r13_bad_token, r14_tabs,
    r15_bom, r16_faces_past_the_vertices_and_usemtl, rp01_foreign_index, rp01_index_is_a_link,
    rp02_report_is_a_file, rp07_report_for_an_unusable_bundle]}


@pytest.fixture
def scratch(tmp_path, rng):
    """(bundle folder, scratch folder): a fresh good bundle at scratch/b."""
    make_bundle(tmp_path / "b", random_clips(rng), "rgb24")
    return tmp_path / "b", tmp_path


def run(case: Case, capsys):
    code = main([str(a) for a in case.args])
    out = capsys.readouterr()
    return code, out.out, out.err


def check(case: Case, root: Path, before: dict, code: int, out: str, err: str) -> None:
    assert code == case.code, (out, err)
    assert "Traceback" not in err and "Traceback" not in out
    if case.error is None:
        assert err == "", err
    else:
        assert err.count("\n") == 1 and err.endswith("\n"), err
        assert err.startswith("gpuanim-check: error: " + case.error), err
    for words in case.says:
        assert words in err, err
    for words in case.stdout:
        assert words in out, out
    after = snapshot(root)
    changed = {k for k in set(before) | set(after)
               if before.get(k) != after.get(k) and not _within(k, case.report, root)}
    assert changed == set(), f"files added, removed or changed: {sorted(changed)}"


@pytest.mark.parametrize("name", CASES)
def test_bad_input(scratch, capsys, name):
    bundle, root = scratch
    case = CASES[name](bundle, root)
    before = snapshot(root)
    check(case, root, before, *run(case, capsys))


# The same through the command, for the cases that once printed a traceback or
# took a wrong turn: the real stderr, the real exit status.
@pytest.mark.parametrize("name", ["mj07_deeply_nested", "r06_nan_in_a_frame",
                                  "mp01_map_up_and_out", "r13_binary_garbage"])
def test_bad_input_command(scratch, run_cli, name):
    bundle, root = scratch
    case = CASES[name](bundle, root)
    before = snapshot(root)
    result = run_cli(*case.args)
    check(case, root, before, result.returncode, result.stdout, result.stderr)


def test_rerun_into_our_own_report(scratch, capsys):
    """RP05: a report folder gpuanim-check wrote may be written again."""
    bundle, root = scratch
    rep = root / "rep"
    assert main([str(bundle), "--report", str(rep)]) == 0
    first = (rep / "index.html").read_text()
    assert "<meta name='generator' content='gpuanim-check'>" in first
    capsys.readouterr()
    before = snapshot(root)
    case = Case([bundle, "--report", rep], 0, stdout=[f"report: {rep / 'index.html'}"],
                report=rep)
    check(case, root, before, *run(case, capsys))
    assert sorted(p.name for p in (rep / "b").iterdir()) == \
        ["errors_Run.png", "errors_Walk.png", "heatmap_Test_Run_AnimMap_RGB24.png",
         "heatmap_Test_Walk_AnimMap_RGB24.png", "silhouettes.png"]


def test_report_on_a_full_disk_simulated(scratch, capsys, monkeypatch):
    """Every picture write fails with ENOSPC: exit 2, one line, the check still printed."""
    bundle, root = scratch
    rep = root / "rep"

    def full(self, fp, *args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(Image.Image, "save", full)
    before = snapshot(root)
    case = Case([bundle, "--report", rep], 2,
                f"{rep / 'b' / 'errors_Walk.png'}: cannot write the report (No space left on "
                "device); free some disk space or choose another --report folder",
                stdout=["PASS: 2 of 2 clip(s)",
                        "1 bundle: 1 passed, 0 failed, 0 unusable; the report could not be "
                        "written\n"], report=rep)
    check(case, root, before, *run(case, capsys))


def test_report_index_on_a_full_disk_simulated(scratch, capsys, monkeypatch):
    bundle, root = scratch
    rep = root / "rep"
    import gpuanim.reportdir

    def full(root_folder, bundles, summary):
        raise OSError(errno.ENOSPC, "No space left on device", str(root_folder / "index.html"))
    monkeypatch.setattr(gpuanim.reportdir, "write_index", full)
    before = snapshot(root)
    case = Case([bundle, "--report", rep, "--json"], 2,
                f"{rep / 'index.html'}: cannot write the report (No space left on device)",
                report=rep)
    code, out, err = run(case, capsys)
    check(case, root, before, code, out, err)
    document = json.loads(out)
    assert document["passed"] is False and document["summary"]["passed"] == 1
    assert document["reportError"].startswith(f"{rep / 'index.html'}: cannot write the report")


@pytest.fixture
def tiny_disk(tmp_path):
    """A 24 KiB tmpfs at tmp_path/disk (root only; skipped where it cannot be mounted)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    if os.geteuid() != 0 or shutil.which("mount") is None:
        pytest.skip("mounting a tmpfs needs root")
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=24k", "tmpfs", str(disk)],
                          capture_output=True, text=True)
    if made.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {made.stderr.strip()}")
    try:
        yield disk
    finally:
        subprocess.run(["umount", str(disk)], check=True)


def test_report_on_a_full_disk(scratch, tiny_disk, run_cli):
    """A real full disk: the command exits 2 with one line, no traceback."""
    bundle, root = scratch
    rep = tiny_disk / "rep"
    before = snapshot(root)
    result = run_cli(bundle, "--report", rep)
    assert result.returncode == 2, result.stdout + result.stderr
    assert "Traceback" not in result.stderr and result.stderr.count("\n") == 1, result.stderr
    assert result.stderr.startswith(f"gpuanim-check: error: {rep}/")
    assert "cannot write the report (No space left on device)" in result.stderr
    assert "PASS: 2 of 2 clip(s)" in result.stdout
    assert result.stdout.endswith("; the report could not be written\n")
    after = snapshot(root)
    assert {k for k in set(before) | set(after) if before.get(k) != after.get(k)
            and not k.startswith("disk")} == set()
    # No half picture or page is left, and the folder may be written again.
    from gpuanim.reportdir import check_report_folder
    for png in rep.rglob("*.png"):
        assert Image.open(png).size[0] > 0, png
    assert check_report_folder(rep) is None
    assert not (rep / ".index.html.partial").exists()


@pytest.mark.parametrize("error, says", [
    (ZeroDivisionError("division by zero"),
     "the check stopped on an unexpected error (ZeroDivisionError: division by zero); this is "
     "a bug in gpuanim-check: please report it with the bundle (GPUANIM_DEBUG=1 shows the "
     "traceback)"),
    (MemoryError(), "ran out of memory; close other programs"),
    (RecursionError("maximum recursion depth exceeded"), "nested too deeply to check"),
])
def test_unexpected_error_makes_one_bundle_unusable(tmp_path, rng, capsys, monkeypatch,
                                                    error, says):
    import gpuanim.check
    good = make_bundle(tmp_path / "a-good", random_clips(rng), "rgb24").path
    bad = make_bundle(tmp_path / "b-bad", random_clips(rng), "rgb24").path
    real = gpuanim.check.check_bundle

    def flaky(path, *args, **kwargs):
        if Path(path) == bad:
            raise error
        return real(path, *args, **kwargs)
    monkeypatch.setattr(gpuanim.check, "check_bundle", flaky)
    monkeypatch.delenv("GPUANIM_DEBUG", raising=False)
    before = snapshot(tmp_path)
    case = Case([tmp_path], 2, f"{bad}: {says}",
                stdout=[f"bundle Test ({good})", "2 bundles: 1 passed, 0 failed, 1 unusable"])
    check(case, tmp_path, before, *run(case, capsys))
    # Developers see the traceback.
    monkeypatch.setenv("GPUANIM_DEBUG", "1")
    with pytest.raises(type(error)):
        main([str(bad)])


def test_unreadable_file_named_by_an_os_error(scratch, capsys, monkeypatch):
    import gpuanim.check
    bundle, root = scratch
    path = bundle / "reference" / "Walk" / "0000.obj"

    def broken(*args, **kwargs):
        raise OSError(errno.EIO, "Input/output error", str(path))
    monkeypatch.setattr(gpuanim.check, "check_bundle", broken)
    monkeypatch.delenv("GPUANIM_DEBUG", raising=False)
    before = snapshot(root)
    case = Case([bundle], 2, f"{path}: cannot read or write a file (Input/output error)")
    check(case, root, before, *run(case, capsys))
