"""Run the package shaders' vertex stage on Mesa llvmpipe over a bundle's maps.

The vertex stage of a pass is compiled (`gpuanim.shaders`) to GLSL 3.30 and executed with
moderngl through transform feedback: each vertex of the baked mesh (and each afterimage
copy) goes in with its UV3 = (vertex id, copy index), and the clip-space position comes
out. Object-to-world and view-projection are identity, so that position is the decoded
object-space position.
"""
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from .manifest import load_manifest
from .maps import load_maps
from .shaders import PIPELINES, Compiler, ShaderError, UnknownName, find_package, parse_shader

PLAY_KEYWORDS = {"loop": "_PLAY_LOOP", "once": "_PLAY_ONCE", "pingpong": "_PLAY_PINGPONG"}
DISPLAY_KEYWORDS = {
    "normal": "_DISPLAY_NORMAL", "trail": "_DISPLAY_TRAIL", "trail-skip": "_DISPLAY_TRAIL_SKIP",
    "motion-blur": "_DISPLAY_MOTION_BLUR", "trail-drift": "_DISPLAY_TRAIL_DRIFT",
    "trail-skip-drift": "_DISPLAY_TRAIL_SKIP_DRIFT",
}
PRECISION_KEYWORDS = {"rgb24": "_PRECISION_RGB24", "rgb24-axis": "_PRECISION_RGB24_AXIS",
                      "rgb24x2": "_PRECISION_RGB24X2", "half": "_PRECISION_HALF"}
# Most afterimage copies a baked mesh holds: IndexFormatRule.MaxCopies in Runtime/Core (the
# bake refuses more), so the shader never sees more either.
MAX_COPIES = 32


class UnknownClip(UnknownName):
    """The bundle has no clip of that name."""


@dataclass
class Afterimage:
    """Afterimage material settings: copies per vertex and the three steps."""

    copies: int = 1
    fade_step: float = 0.2
    anim_step: float = 0.1
    offset_step: Sequence[float] = (0.0, 0.0, 0.0)


@dataclass
class Instance:
    """Per-instance playback, as GPUAnimPlayer writes it: the clip (None: the player's) with
    `_AnimTime` = (start, offset, speed, end = fade-out finish; negative: not ended), fades, and the clip it
    cross-fades from over [cross_start, cross_start + cross_duration]."""

    start: float = 0.0
    offset: float = 0.0
    speed: float = 1.0
    end: float = -1.0
    clip: Optional[str] = None
    fade_in: float = 0.0
    fade_out: float = 0.0
    from_clip: Optional[str] = None
    from_start: float = 0.0
    from_offset: float = 0.0
    from_speed: float = 1.0
    cross_start: float = 0.0
    cross_duration: float = 0.0


@dataclass
class PlayResult:
    """positions : (times, instances, copies, vertices, 3) float32; alpha : (times, instances, copies, vertices)."""

    positions: np.ndarray
    alpha: np.ndarray


_CONTEXT = None


def context():
    """One headless GL context (EGL, llvmpipe) for the process."""
    global _CONTEXT
    if _CONTEXT is None:
        import moderngl
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        try:
            _CONTEXT = moderngl.create_context(standalone=True, backend="egl")
        except Exception as e:  # glcontext raises plain Exceptions
            raise RuntimeError("cannot create a headless OpenGL context (EGL, Mesa llvmpipe): %s" % e) from e
    return _CONTEXT


class Player:
    """Plays one clip of a bundle through a shader pass's vertex stage."""

    def __init__(self, bundle: Path, clip: str, pipeline: str = "builtin", mode: str = "loop",
                 display: str = "normal", pass_name: Optional[str] = None, hardware_blend: bool = True,
                 instancing: bool = False, compiler: Optional[Compiler] = None):
        self.manifest = load_manifest(Path(bundle))
        self.clip = next((c for c in self.manifest.clips if c.name == clip), None)
        if self.clip is None:
            raise UnknownClip("%s has no clip %r (clips: %s)" % (bundle, clip, ", ".join(c.name for c in self.manifest.clips)))
        self.maps = load_maps(self.manifest)[self.clip.map]
        self.compiler = compiler or Compiler()
        shader = parse_shader(self.compiler.package.shader_file(pipeline))
        self.shader_pass = shader.pass_named(pass_name or "Unlit")
        keywords = [PLAY_KEYWORDS[mode], DISPLAY_KEYWORDS[display], PRECISION_KEYWORDS[self.manifest.precision]]
        if instancing:
            keywords.append("UNITY_INSTANCING_ENABLED")
        if self.shader_pass.name == "ShadowCaster" and pipeline == "builtin":
            keywords.append("SHADOWS_DEPTH")
        spirv = self.compiler.spirv(self.shader_pass, "vert", keywords)
        self.glsl = self.compiler.glsl(spirv, "330", "vert")
        self.instancing = instancing
        self.hardware_blend = hardware_blend
        self._build()

    def _build(self):
        ctx = context()
        outputs = ["gl_Position"] + [line.split()[-1].rstrip(";") for line in self.glsl.splitlines()
                                     if line.startswith("out ") and "alpha" in line]
        self.program = ctx.program(vertex_shader=self.glsl, varyings=outputs)
        # Loose uniforms sit in structs with unstable names (_147._Time): index them by member.
        self.uniforms = {}
        for name in self.program:
            member = name.split(".")[-1].split("[")[0]
            self.uniforms.setdefault(member, []).append(self.program[name])
        m = self.manifest
        textures = []
        # As the baker sets them (MapSampling.Filter): bilinear for one-row frames of 8-bit maps.
        filter_linear = self.clip.rows_per_frame == 1 and m.precision in ("rgb24", "rgb24-axis")
        for unit, (name, texels) in enumerate(zip(("_AnimMap", "_AnimMapLow"), self.maps)):
            if name not in self.program:
                continue
            height, width = texels.shape[:2]
            if m.precision == "half":
                texture = ctx.texture((width, height), 4, np.ascontiguousarray(texels, np.float16).tobytes(), dtype="f2")
            else:
                texture = ctx.texture((width, height), 3, np.ascontiguousarray(texels[..., :3], np.uint8).tobytes(),
                                      alignment=1)
            import moderngl
            texture.filter = (moderngl.LINEAR, moderngl.LINEAR) if filter_linear else (moderngl.NEAREST, moderngl.NEAREST)
            texture.repeat_x = texture.repeat_y = False
            texture.use(unit)
            self.program[name].value = unit
            textures.append(texture)
        self.textures = textures
        self.fbo = ctx.simple_framebuffer((1, 1))

    def clip_vector(self, name: Optional[str]):
        """(`_AnimClip` vector, length) of a clip of the bundle (None: the player's clip)."""
        clip = self.clip if name is None else next(c for c in self.manifest.clips if c.name == name)
        return (float(clip.first_row), float(clip.frames), float(clip.rows_per_frame), 1.0 if clip.loop else 0.0), float(clip.length)

    def instance_values(self, instance: Instance):
        """The per-instance properties of an instance, by name."""
        clip, length = self.clip_vector(instance.clip)
        from_clip, from_length = self.clip_vector(instance.from_clip or instance.clip)
        return {
            "_AnimClip": clip,
            "_AnimLength": length,
            "_AnimTime": (instance.start, instance.offset, instance.speed, instance.end),
            "_AnimFade": (instance.fade_in, instance.fade_out, instance.cross_start, instance.cross_duration),
            "_AnimClipFrom": from_clip,
            "_AnimTimeFrom": (instance.from_start, instance.from_offset, instance.from_speed, from_length),
        }

    def set(self, name: str, value):
        for member in self.uniforms.get(name, []):
            member.value = value

    def run(self, times: Sequence[float], afterimage: Afterimage = Afterimage(),
            instances: Sequence[Instance] = (Instance(),)) -> PlayResult:
        """Positions and alpha of every vertex and copy, at each time (seconds, `_GPUAnimTime`)."""
        ctx = context()
        m, clip = self.manifest, self.clip
        identity = tuple(np.eye(4, dtype=np.float32).flatten())
        self.set("unity_ObjectToWorld", identity)
        self.set("unity_MatrixVP", identity)
        height, width = self.maps[0].shape[:2]
        self.set("_AnimMap_TexelSize", (1.0 / width, 1.0 / height, float(width), float(height)))
        offset, scale = m.offset, m.scale
        w = scale[0] if m.precision == "rgb24" else 1.0
        self.set("_SamplerParams", (offset[0], offset[1], offset[2], w))
        self.set("_SamplerScale", (scale[0], scale[1], scale[2], 0.0))
        self.set("_HardwareBlend", 1.0 if self.hardware_blend else 0.0)
        self.set("_CopyCount", float(afterimage.copies))
        self.set("_FadeStep", float(afterimage.fade_step))
        self.set("_AnimStep", float(afterimage.anim_step))
        self.set("_OffsetStep", tuple(float(v) for v in afterimage.offset_step) + (0.0,))
        self.set("_ShadowBias", (0.0, 0.0, 0.0, 0.0))
        self.set("unity_LightShadowBias", (0.0, 0.0, 0.0, 0.0))
        self.set("_LightDirection", (0.0, 1.0, 0.0))
        self.set("SPIRV_Cross_BaseInstance", 0)
        if len(instances) != 1 and not self.instancing:
            raise ValueError("several instances need instancing=True")
        per_instance = [self.instance_values(i) for i in instances]
        for name in per_instance[0]:
            values = [v[name] for v in per_instance]
            if self.instancing:
                member = self.uniforms[name][0]
                member.value = values + [values[-1]] * (member.array_length - len(values))
            else:
                self.set(name, values[0])

        vertex_count = m.vertex_count
        copies = afterimage.copies
        ids = np.tile(np.arange(vertex_count, dtype=np.float32), copies)
        copy_index = np.repeat(np.arange(copies, dtype=np.float32), vertex_count)
        uv3 = np.stack([ids, copy_index], axis=1)
        attributes = [name for name in self.program if name.endswith("uv3")]
        content = []
        buffer_in = ctx.buffer(uv3.tobytes())
        content.append((buffer_in, "2f", attributes[0]))
        vao = ctx.vertex_array(self.program, content)
        n = len(uv3) * len(instances)
        out = ctx.buffer(reserve=n * 5 * 4)
        positions = np.zeros((len(times), len(instances), copies, vertex_count, 3), np.float32)
        alpha = np.zeros((len(times), len(instances), copies, vertex_count), np.float32)
        self.fbo.use()
        import moderngl
        for i, t in enumerate(times):
            self.set("_Time", (t / 20.0, t, 2.0 * t, 3.0 * t))
            self.set("_GPUAnimTime", t)
            vao.transform(out, mode=moderngl.POINTS, vertices=len(uv3), instances=len(instances))
            error = ctx.error
            if error != "GL_NO_ERROR":
                raise RuntimeError("transform feedback failed: " + error)
            data = np.frombuffer(out.read(), np.float32).reshape(len(instances), copies, vertex_count, 5)
            positions[i] = data[..., :3] / data[..., 3:4]
            alpha[i] = data[..., 4]
        vao.release()
        buffer_in.release()
        out.release()
        return PlayResult(positions, alpha)


# Options whose value may start with "-" (negative seconds, offsets): argparse would take
# "--times -0.5,-100" for two options, so such a value is glued on as "--times=-0.5,-100".
_SIGNED_OPTIONS = ("--times", "--offset-step", "--fade-step", "--anim-step", "--copies")


def _glue_signed_values(argv):
    out, i = [], 0
    while i < len(argv):
        word = argv[i]
        if word in _SIGNED_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") \
                and not argv[i + 1].startswith("--"):
            out.append(word + "=" + argv[i + 1])
            i += 2
        else:
            out.append(word)
            i += 1
    return out


def _number(word: str, what: str) -> float:
    import argparse
    try:
        value = float(word)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a number; give %s" % (word, what))
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError("%s is not a finite number; give %s" % (word, what))
    return value


def _times(text: str):
    return [_number(w.strip(), "comma-separated finite seconds, e.g. --times 0,0.25,0.5") for w in text.split(",")]


def _step(text: str) -> float:
    return _number(text.strip(), "a finite number")


def _offset(text: str):
    import argparse
    words = text.split(",")
    if len(words) != 3:
        raise argparse.ArgumentTypeError("%r is not three numbers; give X,Y,Z, e.g. --offset-step 0.1,0,0" % text)
    return [_number(w.strip(), "three finite numbers X,Y,Z, e.g. --offset-step 0.1,0,0") for w in words]


def _copies(text: str) -> int:
    import argparse
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a whole number; give 1 (no afterimage) to %d" % (text, MAX_COPIES))
    if not 1 <= value <= MAX_COPIES:
        raise argparse.ArgumentTypeError("%d is out of range; give 1 (no afterimage) to %d, the most copies a baked "
                                         "mesh holds (IndexFormatRule.MaxCopies)" % (value, MAX_COPIES))
    return value


def _out_problem(out: Path) -> Optional[str]:
    """Why ``--out`` cannot be written (None: it can), checked before anything is rendered."""
    if out.is_dir():
        return "%s is a folder; give a file path ending in .npy, e.g. %s" % (out, out / "positions.npy")
    if out.suffix != ".npy":
        return "%s does not end in .npy; give the file name with .npy, e.g. %s" % (out, out.with_name(out.name + ".npy"))
    folder = out.parent
    if not folder.exists():
        return "%s: the folder %s does not exist; create it first or write elsewhere" % (out, folder)
    if not folder.is_dir():
        return "%s: %s is not a folder" % (out, folder)
    if not os.access(folder, os.W_OK | os.X_OK):
        return "%s: cannot write in the folder %s (permission denied)" % (out, folder)
    return None


def _save(out: Path, data: np.ndarray):
    """Writes ``data`` to exactly ``out``, replacing it only once the whole file is written."""
    partial = out.with_name(".%s.partial-%d" % (out.name, os.getpid()))
    try:
        with open(partial, "wb") as f:
            np.save(f, data)
        os.replace(partial, out)
    finally:
        if partial.exists():
            partial.unlink()


def _first_line(error: Exception) -> str:
    """A tool error in one line: its first line and the first line the tool flagged as an error."""
    lines = [line.strip() for line in str(error).splitlines() if line.strip()]
    if not lines:
        return type(error).__name__
    flagged = next((line for line in lines[1:] if "error" in line.lower()), None)
    return lines[0] + (" " + flagged if flagged else "")


def main(argv=None) -> int:
    """gpuanim-play BUNDLE --clip NAME --times T1,T2,... [--mode loop|once|pingpong]
    [--pipeline builtin|urp] [--copies N] [--package DIR] --out positions.npy

    Writes the decoded object-space positions ``[times, vertices, 3]`` (with ``--copies N``
    above 1: ``[times, copies, vertices, 3]``) as computed by the shader's vertex stage on
    llvmpipe, to exactly the --out file (it must end in .npy, its folder must exist; an
    existing file is replaced).

    The shaders come from --package DIR if given (a checkout of the package: package.json and
    Shaders/), else from the checkout this command runs from, else from the copy installed
    with it (a non-editable install keeps the shaders of the day it was installed).

    Exit status: 0 written; 1 the shader could not be compiled or run; 2 bad usage or input
    (one line on stderr names the argument or file and what to do; nothing is written).

    Examples::

        gpuanim-play /tmp/Fox-rgb24 --clip Run --times 0,0.25,0.5 --out run.npy
        gpuanim-play /tmp/Fox-rgb24 --clip Run --times -0.5,-0.25 --out before.npy
    """
    import argparse

    class Parser(argparse.ArgumentParser):
        def error(self, message):  # bad usage: one line, exit 2
            self.exit(2, "%s: error: %s (see %s --help)\n" % (self.prog, message, self.prog))

    def fail(status: int, message: str):
        parser.exit(status, "gpuanim-play: error: %s\n" % message)

    import inspect
    doc = inspect.cleandoc(main.__doc__).split("\n\n")
    parser = Parser(prog="gpuanim-play", description="\n\n".join(doc[1:4]),
                    epilog="\n\n".join(doc[4:]).replace("::", ":"), formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bundle", type=Path, help="a bundle folder (holding manifest.json)")
    parser.add_argument("--clip", required=True, metavar="NAME", help="the clip to play (a name in the bundle's manifest)")
    parser.add_argument("--times", required=True, type=_times, metavar="T1,T2,...",
                        help="comma-separated finite seconds (the shader clock, _GPUAnimTime); may be negative")
    parser.add_argument("--mode", default="loop", choices=sorted(PLAY_KEYWORDS))
    parser.add_argument("--pipeline", default="builtin", choices=sorted(PIPELINES))
    parser.add_argument("--pass", dest="pass_name", default="Unlit", metavar="PASS", help="shader pass (Unlit, ShadowCaster, DepthOnly)")
    parser.add_argument("--display", default="normal", choices=sorted(DISPLAY_KEYWORDS))
    parser.add_argument("--copies", type=_copies, default=1, metavar="N",
                        help="afterimage copies, 1 (default) to %d (IndexFormatRule.MaxCopies)" % MAX_COPIES)
    parser.add_argument("--fade-step", type=_step, default=0.2, metavar="S", help="afterimage: alpha lost per copy (default 0.2)")
    parser.add_argument("--anim-step", type=_step, default=0.1, metavar="SECONDS", help="afterimage: seconds of animation between copies (default 0.1)")
    parser.add_argument("--offset-step", type=_offset, default=[0.0, 0.0, 0.0], metavar="X,Y,Z", help="X,Y,Z (default 0,0,0)")
    parser.add_argument("--no-hardware-blend", action="store_true", help="two point samples and a lerp everywhere")
    parser.add_argument("--package", type=Path, default=None, metavar="DIR",
                        help="the package folder whose Shaders/ to run (default: this checkout, else the installed copy)")
    parser.add_argument("--out", type=Path, required=True, metavar="FILE.npy",
                        help="the .npy file to write: exactly this path; its folder must exist")
    args = parser.parse_args(_glue_signed_values(list(sys.argv[1:] if argv is None else argv)))
    problem = _out_problem(args.out)
    if problem:
        parser.error("argument --out: " + problem)

    from .errors import BundleError
    package = None
    if args.package is not None:
        try:
            package = find_package(args.package)
        except ShaderError as e:
            parser.error("argument --package: %s" % e)
    try:
        compiler = Compiler(package=package)
    except ShaderError as e:  # no shaders found, or glslang / SPIRV-Cross missing
        fail(2, str(e))
    with compiler:
        try:
            player = Player(args.bundle, args.clip, args.pipeline, args.mode, args.display, args.pass_name,
                            hardware_blend=not args.no_hardware_blend, compiler=compiler)
            after = Afterimage(args.copies, args.fade_step, args.anim_step, args.offset_step)
            result = player.run(args.times, after)
        except BundleError as e:
            fail(2, str(e))
        except UnknownClip as e:
            fail(2, "argument --clip: %s; pass one of those" % e)
        except UnknownName as e:
            fail(2, "argument --pass: %s; pass one of those" % e)
        except ImportError as e:
            fail(2, "%s; install the play extra: pip install \"path/to/Tools~/python[play]\"" % e)
        except ShaderError as e:
            fail(1, _first_line(e))
        except Exception as e:  # OpenGL: no context (RuntimeError), or moderngl's own errors
            if not isinstance(e, RuntimeError) and type(e).__module__.split(".")[0] not in ("moderngl", "_moderngl"):
                raise
            fail(1, "could not run the vertex stage on OpenGL: %s; run bash .ci/setup" % _first_line(e))
    positions = result.positions[:, 0]
    data = positions[:, 0] if args.copies == 1 else positions
    if not np.isfinite(data).all():
        fail(1, "%s: the shader gave non-finite positions; the bundle's maps or manifest hold non-finite values "
                "(run gpuanim-check on it); nothing written" % args.bundle)
    try:
        _save(args.out, data)
    except OSError as e:
        fail(2, "argument --out: %s: cannot write (%s)" % (args.out, e.strerror or e))
    axes = "times x vertices x xyz" if data.ndim == 3 else "times x copies x vertices x xyz"
    print("wrote %s: %s positions (%s) from the %s %s pass" % (args.out, "x".join(map(str, data.shape)), axes,
                                                              args.pipeline, player.shader_pass.name))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
