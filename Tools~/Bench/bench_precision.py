"""The manual's precision tables, measured: every test asset in every precision.

Bakes each real test asset (``../shared/testdata``) with the offline baker
(``.build/bin/gpuanim-bake``) in every precision, atlas layout, checks each
bundle and prints the two marked tables the docs hold (`gpuanim.precision`):
the precision table (every asset) and the Fox life-size table (errors for a
fox 1.0 m long). Paste them between the markers as printed; the docs test
(``tests/test_real_bundles.py``) compares them with a fresh measurement.

With ``--pictures DIR`` it also writes the manual's report pictures of the Fox
rgb24 bundle (``gpuanim-check --report``) into DIR: the error plot of one clip,
the heatmap of the atlas, the silhouettes, and the error plot of the same bundle
with its map converted as sRGB, with its diagnosis.

Usage::

    .venv/bin/python "Tools~/Bench/bench_precision.py" [--testdata DIR] [--work DIR]
        [--pictures DIR]
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from types import SimpleNamespace
from typing import Dict, List, Tuple

from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
PYTHON = ROOT / "Tools~" / "python"
sys.path[:0] = [str(PYTHON), str(PYTHON / "tests")]
BAKE = Path(os.environ.get("GPUANIM_BAKE") or ROOT / ".build" / "bin" / "gpuanim-bake")
ASSETS = ["Fox", "RiggedFigure", "greenman", "SimpleSkin", "AnimatedMorphCube"]
PICTURE_CLIP = "Run"  # the Fox clip whose error plots the manual shows

from breakers import srgb_map  # noqa: E402
from gpuanim import precision as p  # noqa: E402
from gpuanim.check import check_bundle  # noqa: E402
from gpuanim.rules import sanitize  # noqa: E402
from gpuanim.testdata import bake, load_clips, write_frames, write_job  # noqa: E402


def bake_all(testdata: Path, work: Path) -> Dict[Tuple[str, str], Path]:
    """(asset, precision) -> bundle folder, every asset in every precision, atlas."""
    bundles = {}
    (work / "out").mkdir(parents=True, exist_ok=True)
    for asset in ASSETS:
        entries = write_frames(testdata / asset, work, load_clips(testdata / asset))
        for precision in p.PRECISIONS:
            job = write_job(work, asset, entries, precision, "atlas")
            out = work / "out" / f"{asset}-{precision}"
            if out.exists():
                shutil.rmtree(out)
            try:
                bundles[asset, precision] = bake(BAKE, job, out)
            except RuntimeError as e:
                raise SystemExit(f"bench_precision: {e}")
    return bundles


def measure_all(bundles: Dict[Tuple[str, str], Path]) -> List[p.Figures]:
    """Check every bundle (each must pass) and measure it."""
    figures = []
    for (asset, precision), bundle in bundles.items():
        report = check_bundle(bundle)
        if not report.passed:
            raise SystemExit(f"bench_precision: {asset} {precision} fails its check: "
                             f"run gpuanim-check {bundle}")
        figures.append(p.measure(report))
        print(f"measured {asset} {precision}", file=sys.stderr)
    return figures


def tables(figures: List[p.Figures]) -> str:
    """Both marked tables, as the docs hold them."""
    return "\n\n".join([
        p.marked_block(p.PRECISION_KIND,
                       p.markdown_table(p.PRECISION_HEADER, p.precision_rows(figures))),
        p.marked_block(p.LIFE_SIZE_KIND,
                       p.markdown_table(p.LIFE_SIZE_HEADER, p.life_size_rows(figures)))])


def report_pictures(bundle: Path, report: Path) -> Path:
    """``gpuanim-check BUNDLE --report REPORT`` from this checkout's sources; returns
    the bundle's picture folder. Exit 1 (a failing bundle) is expected for a broken one."""
    env = dict(os.environ, PYTHONPATH=str(PYTHON))
    result = subprocess.run([sys.executable, "-m", "gpuanim", str(bundle), "--report",
                             str(report)], capture_output=True, text=True, env=env,
                            timeout=300)
    if result.returncode not in (0, 1):
        raise SystemExit(f"bench_precision: gpuanim-check --report failed:\n{result.stderr}")
    return report / sanitize(bundle.name)


def pictures(fox: Path, work: Path, out: Path) -> List[Path]:
    """The manual's pictures of the Fox rgb24 atlas bundle, and of it broken as sRGB."""
    good = report_pictures(fox, work / "report-good")
    broken = work / "Fox-srgb"
    if broken.exists():
        shutil.rmtree(broken)
    shutil.copytree(fox, broken)
    srgb_map(SimpleNamespace(path=broken))  # the map read as sRGB, written back as linear
    broken_report = check_bundle(broken)
    causes = [d.cause for c in broken_report.clips if c.name == PICTURE_CLIP
              for d in c.diagnoses[:1]]
    if causes != ["srgb"]:
        raise SystemExit(f"bench_precision: the sRGB-broken Fox is diagnosed {causes}, not srgb")
    bad = report_pictures(broken, work / "report-srgb")
    clip = sanitize(PICTURE_CLIP)
    chosen = {
        f"fox-rgb24-errors-{clip}.png": good / f"errors_{clip}.png",
        "fox-rgb24-heatmap.png": good / "heatmap_Fox_Atlas_AnimMap_RGB24.png",
        "fox-rgb24-silhouettes.png": good / "silhouettes.png",
        f"fox-srgb-errors-{clip}.png": bad / f"errors_{clip}.png",
    }
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, source in chosen.items():
        Image.open(source).save(out / name, optimize=True)  # lossless, smaller
        written.append(out / name)
    return written


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--testdata", type=Path, default=ROOT.parent / "shared" / "testdata",
                        help="the real test assets (default: ../shared/testdata)")
    parser.add_argument("--work", type=Path,
                        help="folder for frames, jobs and bundles (default: a temporary one)")
    parser.add_argument("--pictures", type=Path, metavar="DIR",
                        help="also write the manual's report pictures into DIR")
    args = parser.parse_args(argv)
    if not BAKE.is_file():
        parser.exit(2, f"bench_precision: {BAKE} is missing: run bash .ci/build\n")
    missing = [a for a in ASSETS if not (args.testdata / a / "info.json").is_file()]
    if missing:
        parser.exit(2, f"bench_precision: {args.testdata}: no test data for "
                       f"{', '.join(missing)}\n")
    temporary = None
    if args.work is None:
        temporary = tempfile.TemporaryDirectory(prefix="gpuanim-precision.")
        args.work = Path(temporary.name)
    try:
        args.work.mkdir(parents=True, exist_ok=True)
        bundles = bake_all(args.testdata, args.work)
        print(tables(measure_all(bundles)))
        if args.pictures is not None:
            for path in pictures(bundles["Fox", "rgb24"], args.work, args.pictures):
                print(f"picture {path} ({path.stat().st_size} bytes)", file=sys.stderr)
    finally:
        if temporary is not None:
            temporary.cleanup()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
