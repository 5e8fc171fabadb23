"""The report's pictures, drawn with numpy and Pillow (no GL).

- ``errors_<clip>.png``: per-frame error of a clip (largest and mean, in
  quantization steps, log scale) against the bound, with its diagnosis;
- ``heatmap_<map>.png``: the largest error of each texel's vertex, laid over
  the map, clip rows marked;
- ``silhouettes.png``: decoded against reference silhouettes for a few frames
  of each clip (the failing clips first);
- ``lit.png``, for a bundle with a normal stream: the decoded model at the same
  frames, Lambert-lit from its decoded normals (`lit_sheet`); a bundle without
  normals has none, and the report page says so.
"""

from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional

import numpy as np
from PIL import Image, ImageDraw

from . import draw as d
from .check import BundleReport
from .rules import sanitize

PLOT_SIZE = (900, 340)
HEATMAP_WIDTH = (480, 1400)   # the map is scaled (max-pooled) into this width range
HEATMAP_HEIGHT = (120, 700)   # ... and height range, each axis on its own
MIN_WIDTH = 760               # pictures are at least this wide, for their titles
CELL = 200                    # silhouette cell side, pixels
MAX_ARROWS = 600              # error lines a silhouette cell draws at most
SHEET_CLIPS = 4               # clips on the contact sheet, failing (worst) first
REFERENCE_ONLY, DECODED_ONLY, BOTH = (70, 140, 255), (255, 90, 50), (120, 120, 120)
LIT_PICTURE = "lit.png"       # the lit picture's file, for bundles with normals
# The lit picture's light, in the view's frame (across, up, towards the viewer): from the upper
# left, in front.
LIT_LIGHT = (-0.45, 0.6, 0.66)
ERROR_LINE = (170, 20, 20)


def write_pictures(report: BundleReport, folder: Path) -> List[Path]:
    """Write every picture of one bundle into ``folder``; returns their paths."""
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for clip in report.clips:
        path = folder / f"errors_{sanitize(clip.name)}.png"
        _save(error_plot(report, clip), path)
        written.append(path)
    for index, map_set in enumerate(report.manifest.maps):
        path = folder / f"heatmap_{sanitize(map_set.name)}.png"
        _save(heatmap(report, index), path)
        written.append(path)
    path = folder / "silhouettes.png"
    _save(contact_sheet(report), path)
    written.append(path)
    if report.manifest.normals is not None and report.previews and \
            all(p.normals is not None for p in report.previews):
        path = folder / LIT_PICTURE
        _save(lit_sheet(report), path)
        written.append(path)
    return written


def _save(image: Image.Image, path: Path) -> None:
    """Save a picture; an OSError (a full disk, ...) names the file it was writing."""
    try:
        image.save(path)
    except OSError as e:
        try:
            path.unlink(missing_ok=True)  # not half a picture
        except OSError:
            pass
        if e.filename:
            raise
        raise OSError(e.errno, e.strerror or str(e), str(path)) from e


def error_plot(report: BundleReport, clip) -> Image.Image:
    """Per-frame largest and mean error of one clip, in steps, with the bound at 0.5."""
    caption = " ".join(x.sentence() for x in clip.diagnoses[:1]) or \
        ("within bound" if clip.passed else "no known cause fits")
    extra = d.wrapped_height(caption, PLOT_SIZE[0] - 40)
    image = Image.new("RGB", (PLOT_SIZE[0], PLOT_SIZE[1] + extra), d.BACKGROUND)
    draw = ImageDraw.Draw(image)
    status = "PASS" if clip.passed else "FAIL"
    d.text(draw, (20, 12), f"{report.manifest.name} / {clip.name}: {status}, max "
                           f"{clip.max_steps:.3g} steps", 15,
           d.PASS_COLOUR if clip.passed else d.FAIL_COLOUR)
    frames = np.arange(clip.frames)
    finite = [v for v in (clip.frame_max_steps, clip.frame_mean_steps) if v is not None]
    values = np.concatenate(finite)
    values = values[np.isfinite(values) & (values > 0)]
    low = min(0.01, values.min()) if values.size else 0.01
    high = max(1.0, values.max()) if values.size else 1.0
    axes = d.LogAxes((70, 60, PLOT_SIZE[0] - 20, PLOT_SIZE[1] - 50),
                     (0, max(clip.frames - 1, 1)), (low, high))
    axes.frame(draw, "frame", "error (quantization steps)")
    bound = axes.px([0, max(clip.frames - 1, 1)], [0.5, 0.5])
    draw.line([tuple(p) for p in bound], fill=d.PASS_COLOUR, width=1)
    d.text(draw, (bound[1][0] - 4, bound[1][1] - 3), "bound 0.5", 11, d.PASS_COLOUR, "rd")
    dots = clip.frames <= 64
    axes.line(draw, frames, clip.frame_mean_steps, (70, 110, 200), dots=dots)
    axes.line(draw, frames, clip.frame_max_steps, d.FAIL_COLOUR, dots=dots)
    d.text(draw, (PLOT_SIZE[0] - 20, 30), "max per frame", 12, d.FAIL_COLOUR, "ra")
    d.text(draw, (PLOT_SIZE[0] - 140, 30), "mean per frame", 12, (70, 110, 200), "ra")
    d.wrapped(draw, (20, PLOT_SIZE[1] - 6), caption, PLOT_SIZE[0] - 40)
    return image


def heatmap(report: BundleReport, index: int) -> Image.Image:
    """The error of each texel's vertex (steps, max over axes) laid over the map."""
    m = report.manifest
    steps = report.texel_steps[index]
    background = _map_grey(report, index)
    height, width = steps.shape
    fx = _factor(width, HEATMAP_WIDTH)
    fy = _factor(height, HEATMAP_HEIGHT)
    steps_s, grey_s = _resample(steps, fx, fy, np.fmax), _resample(background, fx, fy, np.add)
    rgb, alpha = d.error_colours(steps_s)
    alpha = np.where(np.isnan(steps_s), 0.0, alpha)[..., None]
    pixels = (1 - alpha) * grey_s[..., None] + alpha * rgb
    body = Image.fromarray(np.clip(pixels[::-1], 0, 255).astype(np.uint8), "RGB")  # row 0 at bottom
    over = int(np.count_nonzero(steps > 0.5))
    title = f"{m.name}: map {m.maps[index].name}, {width} x {height} texels; {over} texel(s) over the bound"
    worst = worst_texel(report, index)
    if worst is not None and over:
        title += "; worst " + worst.describe()
    left, right, bottom = 150, 20, 70
    right = max(right, MIN_WIDTH - left - body.width)
    title_width = body.width + left + right - 24
    top = 22 + d.wrapped_height(title, title_width, 14, 3)
    image = Image.new("RGB", (body.width + left + right, body.height + top + bottom), d.BACKGROUND)
    image.paste(body, (left, top))
    draw = ImageDraw.Draw(image)
    d.wrapped(draw, (12, 10), title, title_width, 14, d.FAIL_COLOUR if over else d.PASS_COLOUR, 3)
    if worst is not None and over:
        # A ring around the worst texel: one bad texel of a wide map is a dot a few pixels wide.
        cx = left + _scaled(worst.x, width, fx)
        cy = top + body.height - 1 - _scaled(worst.y, height, fy)
        for radius, colour in ((11, d.INK), (9, (255, 255, 255))):
            draw.ellipse([cx - radius, cy - radius, cx + radius, cy + radius], outline=colour, width=2)
    for clip in (c for c in m.clips if c.map == index):
        y0 = top + body.height - int(clip.first_row * body.height / height)
        y1 = top + body.height - int((clip.first_row + clip.frames * clip.rows_per_frame)
                                     * body.height / height)
        draw.line([(left - 8, y0), (left + body.width, y0)], fill=d.INK)
        d.text(draw, (left - 12, (y0 + y1) / 2), clip.name[:20], 12, anchor="rm")
    _legend(draw, (left, top + body.height + 16), min(body.width, 420))
    return image


@dataclass
class WorstTexel:
    """The texel of a map set with the largest error: its place and what it holds."""

    x: int
    y: int
    steps: float
    clip: str
    frame: int
    vertex: int

    def describe(self) -> str:
        return (f"at texel ({self.x}, {self.y}): clip {self.clip}, frame {self.frame}, "
                f"vertex {self.vertex}, {self.steps:.3g} steps")


def worst_texel(report: BundleReport, index: int) -> Optional[WorstTexel]:
    """The texel of map set ``index`` with the largest error, and the clip, frame and vertex
    it holds; None when no texel holds a vertex."""
    steps = report.texel_steps[index]
    if np.all(np.isnan(steps)):
        return None
    filled = np.where(np.isnan(steps), -np.inf, steps)
    y, x = np.unravel_index(int(np.argmax(filled)), steps.shape)
    width = steps.shape[1]
    for clip in report.manifest.clips:
        rows = clip.frames * clip.rows_per_frame
        if clip.map == index and clip.first_row <= y < clip.first_row + rows:
            frame, row = divmod(int(y) - clip.first_row, clip.rows_per_frame)
            return WorstTexel(int(x), int(y), float(steps[y, x]), clip.name, frame, row * width + int(x))
    return None


def _scaled(i: int, n: int, f: float) -> float:
    """The centre, in picture pixels, of texel ``i`` of ``n`` after `_resample` by ``f``."""
    if f >= 1:
        return (i + 0.5) * int(f)
    target = max(1, int(n * f))
    edges = np.linspace(0, n, target + 1).astype(int)
    return int(np.searchsorted(edges, i, side="right")) - 1 + 0.5


def contact_sheet(report: BundleReport) -> Image.Image:
    """Decoded against reference silhouettes, a row per clip, a cell per frame."""
    order = sorted(range(len(report.clips)), key=lambda i: (report.clips[i].passed,
                                                            -report.clips[i].max_steps))
    rows = [report.previews[i] for i in order[:SHEET_CLIPS]]
    columns = max(len(p.frames) for p in rows)
    width = max(columns * (CELL + 8) + 8, MIN_WIDTH)
    image = Image.new("RGB", (width, len(rows) * (CELL + 26) + 44), d.BACKGROUND)
    draw = ImageDraw.Draw(image)
    for x, (colour, label) in enumerate([(REFERENCE_ONLY, "reference only"),
                                         (DECODED_ONLY, "decoded only"), (BOTH, "both"),
                                         (ERROR_LINE, "vertex over bound: reference-decoded")]):
        draw.rectangle([10 + 130 * x, 14, 24 + 130 * x, 28], fill=colour)
        d.text(draw, (30 + 130 * x, 14), label, 12)
    project = _projection(report)
    faces = _faces(report)
    for r, preview in enumerate(rows):
        for c, frame in enumerate(preview.frames):
            x, y = 8 + c * (CELL + 8), 44 + r * (CELL + 26)
            cell = _silhouettes(project(preview.reference[c]), project(preview.decoded[c]), faces,
                                preview.over[c])
            image.paste(cell, (x, y + 18))
            d.text(draw, (x, y + 2), f"{preview.clip[:16]} f{frame}: {preview.steps[c]:.3g} "
                                     "steps", 12,
                   d.FAIL_COLOUR if preview.steps[c] > 0.5 else d.INK)
    return image


def lit_sheet(report: BundleReport) -> Image.Image:
    """The decoded model, Lambert-lit from its decoded normals, a row per clip (the failing ones
    first, as the silhouettes), a cell per preview frame; each cell names the clip's largest
    normal angle. Needs a bundle with a normal stream (its previews carry the normals)."""
    order = sorted(range(len(report.clips)), key=lambda i: (report.clips[i].passed and report.clips[i].normals_passed,
                                                            -report.clips[i].max_steps))
    rows = order[:SHEET_CLIPS]
    columns = max(len(report.previews[i].frames) for i in rows)
    width = max(columns * (CELL + 8) + 8, MIN_WIDTH)
    image = Image.new("RGB", (width, len(rows) * (CELL + 26) + 44), d.BACKGROUND)
    draw = ImageDraw.Draw(image)
    m = report.manifest
    d.text(draw, (10, 14), f"{m.name}: decoded positions lit from the decoded {m.normals} normals (Lambert, "
                           "light from the upper left front)", 13)
    project, depth, to_view = _view(report)
    light = np.asarray(LIT_LIGHT) / np.linalg.norm(LIT_LIGHT)
    faces = _faces(report)
    for r, index in enumerate(rows):
        preview, clip = report.previews[index], report.clips[index]
        for c, frame in enumerate(preview.frames):
            x, y = 8 + c * (CELL + 8), 44 + r * (CELL + 26)
            positions = preview.decoded[c]
            pixels, _ = d.shade_mesh((CELL, CELL), project(positions), depth(positions),
                                     to_view(preview.normals[c]), faces, light, background=(235, 235, 235))
            image.paste(Image.fromarray(pixels, "RGB"), (x, y + 18))
            normals = clip.normals
            angle = float(normals.frame_max_angle[frame]) if normals is not None else float("nan")
            failing = normals is not None and angle > normals.limit
            d.text(draw, (x, y + 2), f"{preview.clip[:16]} f{frame}: normals {angle:.3g}°", 12,
                   d.FAIL_COLOUR if failing else d.INK)
    return image


def _view(report: BundleReport):
    """The silhouettes' side view (`_projection`), with each position's depth (nearer smaller)
    and the map from model directions to the view's (across, up, towards the viewer)."""
    project = _projection(report)
    low, high = np.array(report.manifest.bounds_min), np.array(report.manifest.bounds_max)
    size = high - low
    up = 1 if size[1] > size.min() or np.all(size == size[0]) else 2
    across = max((a for a in range(3) if a != up), key=lambda a: size[a])
    # A right-handed view frame: towards the viewer is across x up, in the model's axes.
    axes = np.eye(3)
    facing = np.cross(axes[across], axes[up])

    def depth(p: np.ndarray) -> np.ndarray:
        return -(np.asarray(p, np.float64) @ facing)

    def to_view(n: np.ndarray) -> np.ndarray:
        n = np.asarray(n, np.float64)
        return np.stack([n[:, across], n[:, up], n @ facing], axis=1)
    return project, depth, to_view


def _silhouettes(reference: np.ndarray, decoded: np.ndarray, faces,
                 over: np.ndarray) -> Image.Image:
    """One cell: both silhouettes, and a line from reference to decoded for vertices over
    the bound (they show a wrong vertex order even where the silhouettes agree)."""
    a = d.fill_triangles((CELL, CELL), reference, faces)
    b = d.fill_triangles((CELL, CELL), decoded, faces)
    pixels = np.full((CELL, CELL, 3), 235, np.uint8)
    pixels[a & ~b], pixels[b & ~a], pixels[a & b] = REFERENCE_ONLY, DECODED_ONLY, BOTH
    image = Image.fromarray(pixels, "RGB").convert("RGBA")
    bad = np.flatnonzero(over & np.all(np.isfinite(decoded), axis=1))
    if len(bad) > MAX_ARROWS:
        bad = bad[np.linspace(0, len(bad) - 1, MAX_ARROWS).astype(int)]
    lines = Image.new("RGBA", image.size, (0, 0, 0, 0))
    draw = ImageDraw.Draw(lines)
    for v in bad:  # translucent, so the silhouettes still show through
        draw.line([tuple(reference[v]), tuple(decoded[v])], fill=ERROR_LINE + (110,), width=1)
    return Image.alpha_composite(image, lines).convert("RGB")


def _projection(report: BundleReport):
    """Positions -> cell pixels: an orthographic side view that fits the bounds.

    Up is y unless y is the flattest axis (then z: a top view); across is the
    wider of the two others.
    """
    low, high = np.array(report.manifest.bounds_min), np.array(report.manifest.bounds_max)
    size = high - low
    up = 1 if size[1] > size.min() or np.all(size == size[0]) else 2
    across = max((a for a in range(3) if a != up), key=lambda a: size[a])
    extent = max(size[up], size[across], 1e-12) * 1.1
    centre = (low + high) / 2

    def project(p: np.ndarray) -> np.ndarray:
        u = (p[:, across] - centre[across]) / extent + 0.5
        v = 0.5 - (p[:, up] - centre[up]) / extent
        return np.stack([u, v], axis=1) * CELL
    return project


def _faces(report: BundleReport) -> Optional[np.ndarray]:
    """The triangles of the first reference frame (faces are the same in every frame)."""
    clip = report.manifest.clips[0]
    path = report.manifest.folder / clip.reference / "0000.obj"
    try:
        import trimesh
        mesh = trimesh.load(path, process=False, maintain_order=True, force="mesh")
        faces = np.asarray(mesh.faces, dtype=int)
    except Exception:  # no faces, or a file trimesh cannot read: draw points
        return None
    if faces.size == 0 or faces.max() >= report.manifest.vertex_count:
        return None
    return faces


def _map_grey(report: BundleReport, index: int) -> np.ndarray:
    """(H, W) float 0..255: the map's first file as dim grey, for a background."""
    texels = np.asarray(report.maps[index][0][..., :3], dtype=np.float64)
    if report.manifest.precision == "half":
        texels = np.nan_to_num(texels, nan=0.0, posinf=0.0, neginf=0.0)
        low, high = texels.min(axis=(0, 1)), texels.max(axis=(0, 1))
        texels = 255.0 * (texels - low) / np.where(high > low, high - low, 1.0)
    return 60.0 + 0.5 * texels.mean(axis=2)


def _factor(n: int, limits) -> float:
    """Scale for a side of n texels: up by whole texels to the low limit, down to the high."""
    if n < limits[0]:
        return float(int(np.ceil(limits[0] / n)))
    return min(1.0, limits[1] / n)


def _resample(values: np.ndarray, fx: float, fy: float, combine) -> np.ndarray:
    """Scale a (H, W) array: repeat to enlarge, pool blocks to shrink.

    ``combine`` pools: ``np.fmax`` keeps the worst error of a block (NaN only
    where all are), ``np.add`` averages.
    """
    for axis, f in ((1, fx), (0, fy)):
        if f >= 1:
            values = np.repeat(values, int(f), axis=axis)
            continue
        n = values.shape[axis]
        target = max(1, int(n * f))
        edges = np.linspace(0, n, target + 1).astype(int)
        pooled = combine.reduceat(values, edges[:-1], axis=axis)
        if combine is np.add:
            counts = np.diff(edges).reshape([-1 if a == axis else 1 for a in range(2)])
            pooled = pooled / counts
        values = pooled
    return values


def _legend(draw: ImageDraw.ImageDraw, xy, width: int) -> None:
    x0, y0 = xy
    ramp = np.concatenate([np.linspace(0, 0.5, width // 3),
                           0.5 * 10 ** np.linspace(0, 3, width - width // 3)])
    rgb, alpha = d.error_colours(ramp)
    colours = (1 - alpha[:, None]) * 120 + alpha[:, None] * rgb
    for i, colour in enumerate(colours.astype(int)):
        draw.line([(x0 + i, y0), (x0 + i, y0 + 12)], fill=tuple(colour))
    for value, label in ((0, "0"), (0.5, "0.5 bound"), (5, "5"), (50, "50"), (500, "500 steps")):
        i = int(np.argmin(np.abs(ramp - value)))
        d.text(draw, (x0 + i, y0 + 16), label, 11, anchor="ma")
