"""The demo sample's creature through the offline chain, and its six afterimage looks.

``gpuanim-demo-frames`` (built by .ci/build from the sample's engine-free builder) writes the
creature's frames and its recipes (``creature.json``); `bake_creature` bakes them with
``gpuanim-bake``; `play_looks` runs each recipe through a shader's vertex stage on llvmpipe
(`gpuanim.play`); `draw_looks` paints the copies side by side, composited as each recipe's
blend mode does, for the manual.
"""
import argparse
import json
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Sequence

import numpy as np
from PIL import Image, ImageDraw

from . import draw as d
from .play import Afterimage, Player
from .shaders import Compiler, ShaderError, find_package
from .testdata import bake as run_bake, write_job

# DemoLayout's display modes -> gpuanim-play's display names.
DISPLAY = {"Normal": "normal", "Trail": "trail", "TrailSkip": "trail-skip", "MotionBlur": "motion-blur",
           "TrailDrift": "trail-drift", "TrailSkipDrift": "trail-skip-drift"}
ALPHA_CUTOFF = 0.5            # GPUANIM_ALPHA_CUTOFF: opaque drops fainter pixels
CREATURE_COLOUR = np.array([0.35, 0.8, 1.0])  # the trail creature's tint in the sample
PANEL = (170, 260)            # pixels per look
PANEL_BACKGROUND = (24, 26, 32)


@dataclass
class Look:
    """One recipe played at one time: positions (copies, vertices, 3) and alpha (copies, vertices)."""

    name: str
    display: str
    blend: str
    positions: np.ndarray
    alpha: np.ndarray


def write_creature(tool: Path, work: Path) -> dict:
    """Runs gpuanim-demo-frames into ``work`` and returns creature.json (paths made absolute)."""
    work.mkdir(parents=True, exist_ok=True)
    result = subprocess.run([str(tool), str(work)], capture_output=True, text=True, timeout=120)
    if result.returncode != 0:
        raise RuntimeError(f"{tool} failed:\n{result.stderr}")
    creature = json.loads((work / "creature.json").read_text(encoding="utf-8"))
    creature["root"] = str(work)
    return creature


def bake_creature(bake: Path, creature: dict, precision: str = "rgb24") -> Path:
    """Bakes the creature's frames with gpuanim-bake (per-clip layout) and returns the bundle."""
    root, clip = Path(creature["root"]), creature["clip"]
    job = write_job(root, creature["name"], [{"name": clip["name"], "length": clip["length"],
                                             "loop": clip["loop"], "frames": clip["frames"]}],
                    precision, "per-clip")
    return run_bake(bake, job, root / "bundles" / f"{creature['name']}-{precision}")


def play_looks(bundle: Path, creature: dict, time: float, pipeline: str = "builtin",
               compiler: Optional[Compiler] = None) -> List[Look]:
    """Every recipe of the creature at ``time`` (seconds of the shader clock), in recipe order.
    Compiles with ``compiler`` (default: one for this call, removed afterwards)."""
    if compiler is None:
        with Compiler() as own:
            return play_looks(bundle, creature, time, pipeline, own)
    looks = []
    for recipe in creature["recipes"]:
        display = DISPLAY[recipe["displayMode"]]
        player = Player(bundle, creature["clip"]["name"], pipeline=pipeline, display=display, compiler=compiler)
        afterimage = Afterimage(copies=creature["copies"], fade_step=recipe["fadeStep"],
                                anim_step=recipe["animStep"], offset_step=tuple(recipe["offsetStep"]))
        result = player.run([time], afterimage)
        looks.append(Look(recipe["name"], display, recipe["blendMode"], result.positions[0, 0], result.alpha[0, 0]))
    return looks


def _shade(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Per-triangle brightness from a light over the viewer's shoulder (front view, +z away)."""
    a, b, c = (positions[faces[:, i]] for i in range(3))
    normal = np.cross(b - a, c - a)
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    light = np.array([-0.4, 0.5, -0.75])
    light /= np.linalg.norm(light)
    return 0.35 + 0.65 * np.clip(normal @ light, 0.0, 1.0)


def _copy_layer(positions, faces, to_pixels, size):
    """RGB colours and coverage of one copy, painted far to near."""
    layer = Image.new("RGB", size)
    mask = Image.new("L", size)
    paint, cover = ImageDraw.Draw(layer), ImageDraw.Draw(mask)
    shade = _shade(positions, faces)
    order = np.argsort(-positions[faces].mean(axis=1)[:, 2])  # larger z is further from the viewer
    points = to_pixels(positions)
    for f in order:
        triangle = [tuple(p) for p in points[faces[f]].tolist()]
        colour = tuple(int(255 * v) for v in np.clip(CREATURE_COLOUR * shade[f], 0, 1))
        paint.polygon(triangle, fill=colour)
        cover.polygon(triangle, fill=255)
    return np.asarray(layer, np.float64) / 255.0, np.asarray(mask, np.float64) / 255.0


def composite(look: Look, faces: np.ndarray, to_pixels, size) -> np.ndarray:
    """One panel: the copies oldest first, blended as the look's blend mode blends them."""
    image = np.zeros((size[1], size[0], 3)) + np.array(PANEL_BACKGROUND) / 255.0
    for k in reversed(range(len(look.positions))):  # the index buffer draws the oldest copy first
        alpha = float(look.alpha[k].mean())
        if alpha <= 0.0 or (look.blend == "Opaque" and alpha < ALPHA_CUTOFF):
            continue
        colour, cover = _copy_layer(look.positions[k], faces, to_pixels, size)
        weight = cover[..., None] * (1.0 if look.blend == "Opaque" else alpha)
        if look.blend == "Additive":
            image = np.minimum(image + colour * weight, 1.0)
        else:
            image = image * (1.0 - weight) + colour * weight
    return image


def draw_looks(looks: Sequence[Look], faces: np.ndarray, title: str) -> Image.Image:
    """The looks side by side, front view (x right, y up), one shared scale, with their names."""
    everything = np.concatenate([look.positions.reshape(-1, 3) for look in looks])
    low, high = everything.min(axis=0), everything.max(axis=0)
    margin = 14
    scale = min((PANEL[0] - 2 * margin) / max(high[0] - low[0], 1e-9),
                (PANEL[1] - 2 * margin) / max(high[1] - low[1], 1e-9))
    centre_x = 0.5 * (low[0] + high[0])

    def to_pixels(p):
        return np.stack([PANEL[0] / 2 + (p[:, 0] - centre_x) * scale,
                         PANEL[1] - margin - (p[:, 1] - low[1]) * scale], axis=1)

    header, footer = 34, 40
    width = PANEL[0] * len(looks)
    image = Image.new("RGB", (width, header + PANEL[1] + footer), d.BACKGROUND)
    canvas = ImageDraw.Draw(image)
    d.text(canvas, (12, 10), title, 14)
    for i, look in enumerate(looks):
        panel = composite(look, faces, to_pixels, PANEL)
        image.paste(Image.fromarray((panel * 255).round().astype(np.uint8)), (i * PANEL[0], header))
        name, _, rest = look.name.partition(" ")
        d.wrapped(canvas, (i * PANEL[0] + 8, header + PANEL[1] + 4), f"{name}. {rest} ({look.blend})",
                  PANEL[0] - 16, 11)
    return image


def main(argv=None) -> int:
    """python -m gpuanim.looks --out PNG: bake the sample's creature and draw its six looks."""
    parser = argparse.ArgumentParser(prog="python -m gpuanim.looks", description=main.__doc__)
    parser.add_argument("--out", type=Path, required=True, help="PNG to write")
    parser.add_argument("--time", type=float, default=0.7, help="shader clock, seconds (default 0.7)")
    parser.add_argument("--frames-tool", type=Path, default=Path(".build/bin/gpuanim-demo-frames"))
    parser.add_argument("--bake", type=Path, default=Path(".build/bin/gpuanim-bake"))
    parser.add_argument("--package", type=Path, default=None, metavar="DIR",
                        help="the package folder whose Shaders/ to run (default: this checkout, else the installed copy)")
    args = parser.parse_args(argv)
    for tool in (args.frames_tool, args.bake):
        if not tool.is_file():
            parser.exit(2, f"gpuanim.looks: error: {tool} is missing; run bash .ci/build in the package repository "
                           "(or pass --frames-tool and --bake)\n")
    if args.out.is_dir() or args.out.suffix.lower() != ".png":
        parser.exit(2, f"gpuanim.looks: error: argument --out: {args.out} is not a .png file path\n")
    try:
        package = find_package(args.package) if args.package is not None else None
    except ShaderError as e:
        parser.exit(2, "gpuanim.looks: error: argument --package: %s\n" % e)
    try:
        with tempfile.TemporaryDirectory(prefix="gpuanim-looks-") as work, Compiler(package=package) as compiler:
            creature = write_creature(args.frames_tool, Path(work))
            bundle = bake_creature(args.bake, creature)
            looks = play_looks(bundle, creature, args.time, compiler=compiler)
    except ShaderError as e:
        parser.exit(2, "gpuanim.looks: error: %s\n" % str(e).splitlines()[0])
    except RuntimeError as e:
        parser.exit(1, "gpuanim.looks: error: %s\n" % " ".join(str(e).split()))
    faces = np.asarray(creature["triangles"], int).reshape(-1, 3)
    title = (f"The demo sample's six looks at t = {args.time:g} s: {creature['copies']} copies, "
             "decoded by the Built-in RP shader's vertex stage on llvmpipe")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    draw_looks(looks, faces, title).save(args.out, optimize=True)
    print(args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
