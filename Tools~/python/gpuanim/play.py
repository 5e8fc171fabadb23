"""Run the package shaders' vertex stage on Mesa llvmpipe over a bundle's maps.

The vertex stage of a pass is compiled (`gpuanim.shaders`) to GLSL 3.30 and executed with
moderngl through transform feedback: each vertex of the baked mesh (and each afterimage
copy) goes in with its UV3 = (vertex id, copy index), and the clip-space position comes
out. Object-to-world and view-projection are identity, so that position is the decoded
object-space position.
"""
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from .manifest import load_manifest
from .maps import load_maps
from .shaders import SHADER_FILES, Compiler, parse_shader

PLAY_KEYWORDS = {"loop": "_PLAY_LOOP", "once": "_PLAY_ONCE", "pingpong": "_PLAY_PINGPONG"}
DISPLAY_KEYWORDS = {
    "normal": "_DISPLAY_NORMAL", "trail": "_DISPLAY_TRAIL", "trail-skip": "_DISPLAY_TRAIL_SKIP",
    "motion-blur": "_DISPLAY_MOTION_BLUR", "trail-drift": "_DISPLAY_TRAIL_DRIFT",
    "trail-skip-drift": "_DISPLAY_TRAIL_SKIP_DRIFT",
}
PRECISION_KEYWORDS = {"rgb24": "_PRECISION_RGB24", "rgb24-axis": "_PRECISION_RGB24_AXIS",
                      "rgb24x2": "_PRECISION_RGB24X2", "half": "_PRECISION_HALF"}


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
        _CONTEXT = moderngl.create_context(standalone=True, backend="egl")
    return _CONTEXT


class Player:
    """Plays one clip of a bundle through a shader pass's vertex stage."""

    def __init__(self, bundle: Path, clip: str, pipeline: str = "builtin", mode: str = "loop",
                 display: str = "normal", pass_name: Optional[str] = None, hardware_blend: bool = True,
                 instancing: bool = False, compiler: Optional[Compiler] = None):
        self.manifest = load_manifest(Path(bundle))
        self.clip = next((c for c in self.manifest.clips if c.name == clip), None)
        if self.clip is None:
            raise KeyError("%s has no clip %r (clips: %s)" % (bundle, clip, [c.name for c in self.manifest.clips]))
        self.maps = load_maps(self.manifest)[self.clip.map]
        shader = parse_shader(SHADER_FILES[pipeline])
        self.shader_pass = shader.pass_named(pass_name or "Unlit")
        keywords = [PLAY_KEYWORDS[mode], DISPLAY_KEYWORDS[display], PRECISION_KEYWORDS[self.manifest.precision]]
        if instancing:
            keywords.append("UNITY_INSTANCING_ENABLED")
        if self.shader_pass.name == "ShadowCaster" and pipeline == "builtin":
            keywords.append("SHADOWS_DEPTH")
        self.compiler = compiler or Compiler()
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


def main(argv=None) -> int:
    """gpuanim-play BUNDLE --clip NAME --times T1,T2,... [--mode loop|once|pingpong]
    [--pipeline builtin|urp] --out positions.npy

    Writes the decoded object-space positions ``[times, vertices, 3]`` (with ``--copies N``:
    ``[times, copies, vertices, 3]``) as computed by the shader's vertex stage on llvmpipe.

    Example::

        gpuanim-play /tmp/Fox-rgb24 --clip Run --times 0,0.25,0.5 --out run.npy
    """
    import argparse
    parser = argparse.ArgumentParser(prog="gpuanim-play", description=main.__doc__.split("\n\n")[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bundle", type=Path)
    parser.add_argument("--clip", required=True)
    parser.add_argument("--times", required=True, help="comma-separated seconds (the shader clock, _GPUAnimTime)")
    parser.add_argument("--mode", default="loop", choices=sorted(PLAY_KEYWORDS))
    parser.add_argument("--pipeline", default="builtin", choices=sorted(SHADER_FILES))
    parser.add_argument("--pass", dest="pass_name", default="Unlit", help="shader pass (Unlit, ShadowCaster, DepthOnly)")
    parser.add_argument("--display", default="normal", choices=sorted(DISPLAY_KEYWORDS))
    parser.add_argument("--copies", type=int, default=1)
    parser.add_argument("--fade-step", type=float, default=0.2)
    parser.add_argument("--anim-step", type=float, default=0.1)
    parser.add_argument("--offset-step", default="0,0,0")
    parser.add_argument("--no-hardware-blend", action="store_true", help="two point samples and a lerp everywhere")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    from .errors import BundleError
    try:
        times = [float(t) for t in args.times.split(",")]
        player = Player(args.bundle, args.clip, args.pipeline, args.mode, args.display, args.pass_name,
                        hardware_blend=not args.no_hardware_blend)
        after = Afterimage(args.copies, args.fade_step, args.anim_step,
                           [float(v) for v in args.offset_step.split(",")])
        result = player.run(times, after)
    except (BundleError, KeyError, ValueError) as e:
        parser.exit(2, "gpuanim-play: error: %s\n" % e)
    positions = result.positions[:, 0]
    np.save(args.out, positions[:, 0] if args.copies == 1 else positions)
    print("wrote %s: %s positions from the %s %s pass" % (args.out, "x".join(map(str, positions.shape)),
                                                         args.pipeline, player.shader_pass.name))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
