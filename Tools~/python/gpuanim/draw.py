"""Small drawing helpers on Pillow and numpy: text, plot axes, colour ramps, triangles."""

import math
import textwrap
from functools import lru_cache
from typing import Sequence, Tuple

import numpy as np
from PIL import Image, ImageDraw, ImageFont

BACKGROUND = (250, 250, 250)
INK = (30, 30, 30)
GRID = (215, 215, 215)
PASS_COLOUR, FAIL_COLOUR = (20, 130, 60), (200, 30, 30)
# Triangles larger than this (in pixels, longest edge) are filled by Pillow;
# smaller ones are splatted at their corners, edge midpoints and centre.
SMALL_TRIANGLE = 2.5
# At most this many large triangles a silhouette: a mesh decoded in the wrong
# vertex order is all large triangles, and a sample of them shows it as well.
MAX_LARGE_TRIANGLES = 4000


@lru_cache(maxsize=None)
def font(size: int = 13) -> ImageFont.ImageFont:
    """Pillow's built-in font at ``size`` pixels (a bitmap font without FreeType)."""
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        return ImageFont.load_default()


def text(draw: ImageDraw.ImageDraw, xy, s: str, size: int = 13, fill=INK,
         anchor: str = "la") -> None:
    draw.text(xy, s, fill=fill, font=font(size), anchor=anchor)


def wrapped(draw: ImageDraw.ImageDraw, xy, s: str, width_px: int, size: int = 12,
            fill=INK, max_lines: int = 6) -> int:
    """Draw ``s`` wrapped to ``width_px``; returns the height used."""
    chars = max(20, int(width_px / (0.55 * size)))
    lines = textwrap.wrap(s, chars)[:max_lines]
    for i, line in enumerate(lines):
        text(draw, (xy[0], xy[1] + i * (size + 3)), line, size, fill)
    return len(lines) * (size + 3)


def wrapped_height(s: str, width_px: int, size: int = 12, max_lines: int = 6) -> int:
    chars = max(20, int(width_px / (0.55 * size)))
    return min(len(textwrap.wrap(s, chars)), max_lines) * (size + 3)


class LogAxes:
    """A plot box with a linear x axis and a log10 y axis.

    Parameters
    ----------
    box : (left, top, right, bottom) int
        The plot area in pixels.
    x_range : (float, float)
    y_range : (float, float)
        Both positive; the y axis spans whole decades that hold them.
    """

    def __init__(self, box: Tuple[int, int, int, int], x_range, y_range):
        self.box = box
        self.x0, self.x1 = x_range if x_range[1] > x_range[0] else (x_range[0] - 1, x_range[0] + 1)
        self.d0 = math.floor(math.log10(y_range[0]))
        self.d1 = max(math.ceil(math.log10(y_range[1])), self.d0 + 1)

    def px(self, x, y) -> np.ndarray:
        """(n, 2) pixel positions of data points; y is clamped into the axis."""
        left, top, right, bottom = self.box
        x = np.asarray(x, dtype=np.float64)
        y = np.log10(np.clip(np.asarray(y, dtype=np.float64), 10.0 ** self.d0, 10.0 ** self.d1))
        u = left + (x - self.x0) / (self.x1 - self.x0) * (right - left)
        v = bottom - (y - self.d0) / (self.d1 - self.d0) * (bottom - top)
        return np.stack([u, v], axis=-1)

    def frame(self, draw: ImageDraw.ImageDraw, x_label: str, y_label: str) -> None:
        left, top, right, bottom = self.box
        for d in range(self.d0, self.d1 + 1):
            (_, v), = self.px([self.x0], [10.0 ** d])
            draw.line([(left, v), (right, v)], fill=GRID)
            text(draw, (left - 6, v), f"1e{d}" if abs(d) > 2 else f"{10.0 ** d:g}", 11,
                 anchor="rm")
        for x in _ticks(self.x0, self.x1):
            (u, _), = self.px([x], [1.0])
            draw.line([(u, bottom), (u, bottom + 4)], fill=INK)
            text(draw, (u, bottom + 6), f"{x:g}", 11, anchor="ma")
        draw.rectangle(self.box, outline=INK)
        text(draw, ((left + right) / 2, bottom + 22), x_label, 12, anchor="ma")
        text(draw, (left, top - 6), y_label, 12, anchor="ld")

    def line(self, draw: ImageDraw.ImageDraw, x, y, fill, width: int = 2,
             dots: bool = False) -> None:
        """A polyline through the points; a dot at each point too with ``dots``."""
        points = [tuple(p) for p in self.px(x, y)]
        if len(points) > 1:
            draw.line(points, fill=fill, width=width, joint="curve")
        if dots or len(points) == 1:
            for u, v in points:
                draw.ellipse([u - 3, v - 3, u + 3, v + 3], fill=fill)


def _ticks(lo: float, hi: float, count: int = 8) -> Sequence[float]:
    raw = (hi - lo) / count
    step = 10 ** math.floor(math.log10(raw)) if raw > 0 else 1
    for m in (1, 2, 5, 10):
        if step * m >= raw:
            step *= m
            break
    step = max(step, 1)
    return np.arange(math.ceil(lo / step) * step, hi + 1e-9, step)


def error_colours(steps: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Colour and opacity of errors in quantization steps.

    Within the bound (0..0.5 steps) a faint blue that brightens with the
    error; over it, yellow through red to magenta over three decades.

    Returns
    -------
    rgb : (..., 3) float64 0..255
    alpha : (...) float64 0..1
    """
    steps = np.nan_to_num(np.asarray(steps, dtype=np.float64), nan=0.0, posinf=1e9)
    inside = np.clip(steps / 0.5, 0, 1)
    over = np.clip(np.log10(np.maximum(steps, 0.5) / 0.5) / 3.0, 0, 1)
    blue = np.stack([40 + 60 * inside, 90 + 90 * inside, 160 + 95 * inside], axis=-1)
    hot = np.stack([np.full_like(over, 255) - 55 * over, 220 * (1 - over) ** 1.5,
                    200 * np.clip(over * 2 - 1, 0, 1)], axis=-1)
    failing = (steps > 0.5)[..., None]
    rgb = np.where(failing, hot, blue)
    alpha = np.where(steps > 0.5, 1.0, 0.25 + 0.5 * inside)
    return rgb, alpha


def fill_triangles(size: Tuple[int, int], points: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Rasterise triangles into a mask.

    Parameters
    ----------
    size : (width, height)
    points : (n, 2) float
        Pixel positions.
    faces : (m, 3) int, or None
        Triangles; None (or empty) splats the points.

    Returns
    -------
    mask : (height, width) bool
    """
    width, height = size
    mask = np.zeros((height, width), bool)
    finite = np.all(np.isfinite(points), axis=1)
    if faces is None or len(faces) == 0:
        _splat(mask, points[finite], radius=1)
        return mask
    faces = faces[np.all(finite[faces], axis=1)]
    corners = points[faces]  # (m, 3, 2)
    edge = np.max(np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2), axis=1)
    small = corners[edge <= SMALL_TRIANGLE]
    _splat(mask, np.concatenate([small.reshape(-1, 2),
                                 (0.5 * (small + np.roll(small, 1, axis=1))).reshape(-1, 2),
                                 small.mean(axis=1)]))
    large = corners[edge > SMALL_TRIANGLE]
    if len(large) > MAX_LARGE_TRIANGLES:
        large = large[np.linspace(0, len(large) - 1, MAX_LARGE_TRIANGLES).astype(int)]
    if len(large):
        image = Image.new("1", size)
        draw = ImageDraw.Draw(image)
        for triangle in large.reshape(len(large), -1).tolist():
            draw.polygon(triangle, fill=1)
        mask |= np.asarray(image, dtype=bool)
    return mask


def _splat(mask: np.ndarray, points: np.ndarray, radius: int = 0) -> None:
    """Set the pixels at points, and those within ``radius`` (a square) of them."""
    height, width = mask.shape
    base = np.round(points).astype(int)
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            p = base + (dx, dy)
            keep = (p[:, 0] >= 0) & (p[:, 0] < width) & (p[:, 1] >= 0) & (p[:, 1] < height)
            mask[p[keep, 1], p[keep, 0]] = True


def shade_mesh(size: Tuple[int, int], points: np.ndarray, depth: np.ndarray, normals: np.ndarray,
               faces, light: np.ndarray, albedo=(0.85, 0.8, 0.72), ambient: float = 0.22,
               background=BACKGROUND) -> Tuple[np.ndarray, np.ndarray]:
    """A mesh drawn with Lambert shading: each pixel's normal blended from its triangle's corner
    normals (barycentric weights, renormalized), nearest triangle in front (a depth buffer).

    Parameters
    ----------
    size : (width, height)
    points : (n, 2) float
        Pixel positions of the vertices.
    depth : (n,) float
        Their distance along the view; smaller is nearer.
    normals : (n, 3) float
        Unit normals, in the space of ``light``.
    faces : (m, 3) int, or None
        Triangles; None (or empty) splats the vertices, each with its own normal.
    light : (3,) float
        Unit direction towards the light.

    Returns
    -------
    rgb : (height, width, 3) uint8
        ``albedo x (ambient + (1 - ambient) x max(0, N.L))`` where the mesh is, ``background``
        elsewhere.
    mask : (height, width) bool
        Where the mesh is.
    """
    width, height = size
    z = np.full((height, width), np.inf)
    n = np.zeros((height, width, 3))
    points, depth, normals = (np.asarray(a, np.float64) for a in (points, depth, normals))
    finite = np.all(np.isfinite(points), axis=1) & np.isfinite(depth) & np.all(np.isfinite(normals), axis=1)
    if faces is None or len(faces) == 0:
        _splat_depth(z, n, points[finite], depth[finite], normals[finite])
    else:
        faces = np.asarray(faces)[np.all(finite[np.asarray(faces)], axis=1)]
        corners = points[faces]
        edge = np.max(np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2), axis=1)
        small, large = faces[edge <= SMALL_TRIANGLE], faces[edge > SMALL_TRIANGLE]
        if len(small):
            # Corners, edge midpoints and centre of each small triangle, each with its blend.
            weights = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [.5, .5, 0], [0, .5, .5], [.5, 0, .5],
                                [1 / 3, 1 / 3, 1 / 3]])
            blend = lambda values: np.einsum("kc,mc...->mk...", weights, values[small]).reshape(  # noqa: E731
                (-1,) + values.shape[1:])
            _splat_depth(z, n, blend(points), blend(depth), blend(normals))
        if len(large) > MAX_LARGE_TRIANGLES:
            large = large[np.linspace(0, len(large) - 1, MAX_LARGE_TRIANGLES).astype(int)]
        for face in large:
            _raster_triangle(z, n, points[face], depth[face], normals[face])
    mask = np.isfinite(z)
    length = np.linalg.norm(n, axis=-1, keepdims=True)
    unit = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
    lambert = np.maximum(unit @ np.asarray(light, np.float64), 0.0)
    shade = np.asarray(albedo)[None, None, :] * (ambient + (1.0 - ambient) * lambert)[..., None] * 255.0
    rgb = np.where(mask[..., None], shade, np.asarray(background, np.float64))
    return np.clip(np.round(rgb), 0, 255).astype(np.uint8), mask


def _splat_depth(z: np.ndarray, n: np.ndarray, points: np.ndarray, depth: np.ndarray,
                 normals: np.ndarray) -> None:
    """Writes points (their pixels) where they are nearer than what is there."""
    height, width = z.shape
    p = np.round(points).astype(int)
    keep = (p[:, 0] >= 0) & (p[:, 0] < width) & (p[:, 1] >= 0) & (p[:, 1] < height)
    p, depth, normals = p[keep], depth[keep], normals[keep]
    order = np.argsort(-depth, kind="stable")  # far first: the nearest write of a pixel is last
    y, x = p[order, 1], p[order, 0]
    nearer = depth[order] < z[y, x]
    y, x, order = y[nearer], x[nearer], order[nearer]
    z[y, x] = depth[order]
    n[y, x] = normals[order]


def _raster_triangle(z: np.ndarray, n: np.ndarray, corners: np.ndarray, depth: np.ndarray,
                     normals: np.ndarray) -> None:
    """One triangle into the depth buffer: pixel centres inside it, weights by barycentrics."""
    height, width = z.shape
    (x0, y0), (x1, y1), (x2, y2) = corners
    area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    if area == 0:
        return
    left, right = max(int(np.floor(corners[:, 0].min())), 0), min(int(np.ceil(corners[:, 0].max())), width - 1)
    top, bottom = max(int(np.floor(corners[:, 1].min())), 0), min(int(np.ceil(corners[:, 1].max())), height - 1)
    if left > right or top > bottom:
        return
    ys, xs = np.mgrid[top:bottom + 1, left:right + 1]
    px, py = xs + 0.5, ys + 0.5
    w1 = ((px - x0) * (y2 - y0) - (x2 - x0) * (py - y0)) / area
    w2 = ((x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)) / area
    w0 = 1.0 - w1 - w2
    inside = (w0 >= 0) & (w1 >= 0) & (w2 >= 0)
    if not inside.any():
        return
    w = np.stack([w0[inside], w1[inside], w2[inside]], axis=1)
    d = w @ depth
    y, x = ys[inside], xs[inside]
    nearer = d < z[y, x]
    z[y[nearer], x[nearer]] = d[nearer]
    n[y[nearer], x[nearer]] = w[nearer] @ normals
