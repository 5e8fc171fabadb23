"""Run the package shaders' vertex stage on Mesa llvmpipe over a bundle's maps.

The vertex stage of a pass is compiled (`gpuanim.shaders`) to GLSL 3.30 and executed with
moderngl through transform feedback: each vertex of the baked mesh (and each afterimage
copy) goes in with its UV3 = (vertex id, copy index), and the clip-space position comes
out. Object-to-world and view-projection are identity unless given, so that position is the
decoded object-space position.

What the pass includes from Unity comes from a library target (`gpuanim.unitylib`): the
compiler's (the stand-ins by default), or ``library=`` (``urp-10.10.1/gles3``,
``urp-10.10.1/vulkan``, ``builtin-2019.4.1/glcore``, ...: Unity's real libraries). Unity's
uniforms are bound by member name wherever the library puts them (UnityPerDraw, $Global,
UnityPerMaterial), and in instancing variants each instance gets its own entry of Unity's
array-of-structs instancing buffers (``unity_Builtins0Array[i].unity_ObjectToWorldArray``,
``GPUAnimInstanceArray[i]._AnimTime``), so instances with their own object matrices stand
in their own places.
"""
import math
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Optional, Sequence

import numpy as np

from .manifest import load_manifest
from .maps import load_maps
from .shaders import PIPELINES, Compiler, ShaderError, UnknownName, find_package, parse_shader
from .unitylib import INSTANCING_KEYWORD, TARGETS, LibraryError, library_root, library_target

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
    # The instance's object-to-world matrix (4x4, rows; None: identity). Only real libraries
    # place instancing draws apart (the stand-ins have one unity_ObjectToWorld for all).
    object_to_world: Optional[Sequence[Sequence[float]]] = None


@dataclass
class PlayResult:
    """positions : (times, instances, copies, vertices, 3) float32; alpha : (times, instances, copies, vertices);
    outputs : every other vertex output by its name in the HLSL (``positionCSNoJitter``, ...), each
    (times, instances, copies, vertices, components)."""

    positions: np.ndarray
    alpha: np.ndarray
    outputs: Dict[str, np.ndarray] = None


_CONTEXT = None

# Half-float rounding in GLSL 3.30: 11 significant bits, subnormals below 2^-14 in steps of 2^-24.
_HALF_FETCH = """
float gpuanimHalf(float x)
{
    float a = abs(x);
    float step = a < 6.103515625e-05 ? 5.9604644775390625e-08 : exp2(floor(log2(a)) - 10.0);
    return round(x / step) * step;
}
vec4 gpuanimHalfFetch(sampler2D map, vec2 uv, float lod)
{
    vec4 v = textureLod(map, uv, lod);
    return vec4(gpuanimHalf(v.x), gpuanimHalf(v.y), gpuanimHalf(v.z), gpuanimHalf(v.w));
}
"""


def round_fetches_to_half(glsl: str, maps: Sequence[str]) -> str:
    """The GLSL with every textureLod of ``maps`` rounded to half precision (fp16), as a mobile
    GPU returns a fetch from a texture declared at default precision (Unity's PlatformDefault
    sampler precision), which a map declared ``Texture2D_float`` / ``TEXTURE2D_FLOAT`` is not."""
    names = "|".join(map(re.escape, sorted(maps, key=len, reverse=True)))
    # A map read through a SamplerState is SPIRV-Cross's SPIRV_Cross_Combined<texture><sampler>.
    pattern = re.compile(r"textureLod\((SPIRV_Cross_Combined(?:%s)sampler\w*|(?:%s))\s*," % (names, names))
    rounded, count = pattern.subn(lambda m: "gpuanimHalfFetch(%s," % m.group(1), glsl)
    if count == 0:
        raise ShaderError("no fetch of %s in the compiled vertex stage to round to half precision" % ", ".join(maps))
    main = rounded.index("void main()")
    return rounded[:main] + _HALF_FETCH + "\n" + rounded[main:]


# A map declaration in the package's shader source: full precision or the platform's default.
_FULL_MAP = re.compile(r"(?:TEXTURE2D_FLOAT\(\s*(\w+)\s*\)|\b(?:Texture2D_float|sampler2D_float|Texture2D<float4>)\s+(\w+))")
_DEFAULT_MAP = re.compile(r"(?:TEXTURE2D(?:_HALF)?\(\s*(\w+)\s*\)|\b(?:Texture2D|sampler2D|sampler2D_half|Texture2D_half|Texture2D<half4>)\s+(\w+)\s*;)")


def default_precision_maps(source: str) -> list:
    """The maps (``_AnimMap``, ``_AnimMapLow``) a shader source declares at the platform's default
    precision (half on mobile): the fetches a mobile GPU rounds to fp16."""
    code = re.sub(r"//.*", "", source)
    full = {a or b for a, b in _FULL_MAP.findall(code)}
    default = {a or b for a, b in _DEFAULT_MAP.findall(code)}
    return sorted(name for name in default - full if name in ("_AnimMap", "_AnimMapLow"))


# Components of a GLSL vertex output, by type.
_COMPONENTS = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}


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


# Uniforms in a struct array: <instance>.<array>[<index>].<member> (Unity's instancing buffers).
_ARRAY_MEMBER = re.compile(r"(\w+)\[(\d+)\]\.(\w+)$")
# The array size of Unity's instancing buffers where it is "flexible" (GL, Vulkan: 2 in the
# compiled code, resized by Unity at run time to the instances of a draw) and of the stand-ins.
_INSTANCING_STRUCT = re.compile(r"struct (UnityInstancing_\w+)\n\{\n(.*?)\n\};", re.S)


def _resize_instancing_arrays(glsl: str, count: int) -> str:
    """The GLSL with every array of Unity's instancing buffers sized ``count``, as Unity sizes
    them for a draw."""
    def resize(m):
        return m.group(0).replace(m.group(2), re.sub(r"\[\d+\];", "[%d];" % count, m.group(2)))
    return _INSTANCING_STRUCT.sub(resize, glsl)


def _gl_matrix(matrix) -> tuple:
    """A 4x4 matrix (rows, as in maths: world = M @ [p, 1]) as moderngl's uniform value for the
    HLSL float4x4 that SPIRV-Cross declares: HLSL's mul(M, v) becomes ``v * mat`` in its GLSL, so
    the GLSL matrix holds M transposed, whose column-major values are M's rows in order."""
    return tuple(float(v) for v in np.asarray(matrix, np.float64).reshape(4, 4).flatten())


class Player:
    """Plays one clip of a bundle through a shader pass's vertex stage.

    ``library``: the library target the pass is compiled against (None: the compiler's, the
    stand-ins unless it was made with another). ``half_fetch``: maps (``_AnimMap``,
    ``_AnimMapLow``) whose fetches are rounded to half precision, as a mobile GPU samples a
    texture declared at default precision (`default_precision_maps`)."""

    def __init__(self, bundle: Path, clip: str, pipeline: str = "builtin", mode: str = "loop",
                 display: str = "normal", pass_name: Optional[str] = None, hardware_blend: bool = True,
                 instancing: bool = False, compiler: Optional[Compiler] = None, library=None,
                 half_fetch: Sequence[str] = ()):
        self.manifest = load_manifest(Path(bundle))
        self.clip = next((c for c in self.manifest.clips if c.name == clip), None)
        if self.clip is None:
            raise UnknownClip("%s has no clip %r (clips: %s)" % (bundle, clip, ", ".join(c.name for c in self.manifest.clips)))
        self.maps = load_maps(self.manifest)[self.clip.map]
        self.compiler = compiler or Compiler()
        try:
            self.library = self.compiler.target if library is None else library_target(library)
        except LibraryError as e:
            raise ShaderError(str(e))
        if not self.library.serves(pipeline):
            raise ShaderError("the %s library cannot compile the %s shader; pick a %s target"
                              % (self.library, pipeline, pipeline))
        shader = parse_shader(self.compiler.package.shader_file(pipeline))
        self.shader_pass = shader.pass_named(pass_name or "Unlit")
        keywords = [PLAY_KEYWORDS[mode], DISPLAY_KEYWORDS[display], PRECISION_KEYWORDS[self.manifest.precision]]
        if instancing:
            keywords.append(INSTANCING_KEYWORD)
        if self.shader_pass.name == "ShadowCaster" and pipeline == "builtin":
            keywords.append("SHADOWS_DEPTH")
        self.keywords = keywords
        spirv = self.compiler.spirv(self.shader_pass, "vert", keywords, self.library)
        self.glsl = self.compiler.glsl(spirv, "330", "vert")
        if half_fetch:
            self.glsl = round_fetches_to_half(self.glsl, half_fetch)
        self.instancing = instancing
        self.hardware_blend = hardware_blend
        self.capacity = 1
        self._build(self.glsl)

    def _build(self, glsl: str):
        ctx = context()
        import moderngl
        # Every vertex output is captured, gl_Position first: (GLSL name, HLSL name, components).
        self.outputs = [("gl_Position", "positionCS", 4)]
        for line in glsl.splitlines():
            words = line.rstrip(";").split()
            if len(words) == 3 and words[0] == "out" and words[1] in _COMPONENTS:
                self.outputs.append((words[2], words[2].replace("_entryPointOutput_", ""), _COMPONENTS[words[1]]))
        self.program = ctx.program(vertex_shader=glsl, varyings=[name for name, _, _ in self.outputs])
        # Loose uniforms sit in structs with unstable names (_147._Time): index them by member;
        # members of struct arrays (Unity's instancing buffers) by member and index.
        self.uniforms: Dict[str, list] = {}
        self.instanced: Dict[str, Dict[int, object]] = {}
        for name in self.program:
            member = self.program[name]
            if not isinstance(member, moderngl.Uniform):
                continue
            m = _ARRAY_MEMBER.search(name)
            if m:
                self.instanced.setdefault(m.group(3), {})[int(m.group(2))] = member
            else:
                self.uniforms.setdefault(name.split(".")[-1].split("[")[0], []).append(member)
        counts = [len(v) for v in self.instanced.values()]
        counts += [u.array_length for name in ("_AnimClip", "_AnimTime") for u in self.uniforms.get(name, [])]
        self.capacity = max(counts + [1]) if self.instancing else 1
        self._bind_maps(ctx)
        self.fbo = ctx.simple_framebuffer((1, 1))

    def _bind_maps(self, ctx):
        """Binds the maps to every sampler that reads them (``_AnimMap``; or SPIRV-Cross's combined
        ``SPIRV_Cross_Combined<texture><sampler>`` for a Texture2D read through a SamplerState):
        the map's own filter as the baker sets it (bilinear for one-row frames of 8-bit maps),
        point sampling through a sampler whose name says point."""
        import moderngl
        m = self.manifest
        filter_linear = self.clip.rows_per_frame == 1 and m.precision in ("rgb24", "rgb24-axis")
        textures = {}
        for name, texels in zip(("_AnimMap", "_AnimMapLow"), self.maps):
            height, width = texels.shape[:2]
            if m.precision == "half":
                texture = ctx.texture((width, height), 4, np.ascontiguousarray(texels, np.float16).tobytes(), dtype="f2")
            else:
                texture = ctx.texture((width, height), 3, np.ascontiguousarray(texels[..., :3], np.uint8).tobytes(),
                                      alignment=1)
            textures[name] = texture
        self.textures, self.samplers = list(textures.values()), []
        unit = 0
        for name in self.program:
            member = self.program[name]
            if not isinstance(member, moderngl.Uniform) or not name.startswith(("_AnimMap", "SPIRV_Cross_Combined")):
                continue
            combined = name[len("SPIRV_Cross_Combined"):] if name.startswith("SPIRV_Cross_Combined") else name
            texture_name = next((t for t in ("_AnimMapLow", "_AnimMap") if combined.startswith(t)), None)
            if texture_name is None:
                continue
            sampler_name = combined[len(texture_name):]
            linear = filter_linear and "point" not in sampler_name.lower()
            sampler = ctx.sampler(texture=textures[texture_name], repeat_x=False, repeat_y=False,
                                  filter=(moderngl.LINEAR, moderngl.LINEAR) if linear else (moderngl.NEAREST, moderngl.NEAREST))
            sampler.use(unit)
            member.value = unit
            self.samplers.append((unit, sampler))
            unit += 1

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

    def set_per_instance(self, name: str, values: list) -> bool:
        """Sets a per-instance value: Unity's array-of-structs entries ``X[i].name``, or the
        stand-ins' ``name[i]`` arrays, or (one instance, no instancing) ``name`` itself. False:
        the program does not read it."""
        if name in self.instanced:
            for index, member in self.instanced[name].items():
                member.value = values[min(index, len(values) - 1)]
            return True
        members = self.uniforms.get(name, [])
        for member in members:
            if self.instancing and member.array_length > 1:
                member.value = list(values) + [values[-1]] * (member.array_length - len(values))
            else:
                member.value = values[0]
        return bool(members)

    def run(self, times: Sequence[float], afterimage: Afterimage = Afterimage(),
            instances: Sequence[Instance] = (Instance(),), view_projection=None,
            previous_times: Optional[Sequence[float]] = None) -> PlayResult:
        """Positions and alpha of every vertex and copy, at each time (seconds, `_GPUAnimTime`).

        positions are clip.xyz / clip.w; with the default identity view-projection (and
        object-to-world), the object-space positions. ``view_projection`` (4x4 rows) is set as
        Unity's unity_MatrixVP (and glstate_matrix_projection, with unity_MatrixV identity), and
        as URP's non-jittered and previous view-projection (_NonJitteredViewProjMatrix,
        _PrevViewProjMatrix). ``previous_times``: `_GPUAnimTimePrevious` at each time, the
        clock's value the frame before (default: the same time, no motion)."""
        ctx = context()
        m, clip = self.manifest, self.clip
        if len(instances) != 1 and not self.instancing:
            raise ValueError("several instances need instancing=True")
        if len(instances) > self.capacity and self.instancing:
            self._build(_resize_instancing_arrays(self.glsl, len(instances)))
        identity = np.eye(4)
        vp = identity if view_projection is None else np.asarray(view_projection, np.float64)
        self.set("unity_MatrixVP", _gl_matrix(vp))
        self.set("glstate_matrix_projection", _gl_matrix(vp))
        self.set("unity_MatrixV", _gl_matrix(identity))
        self.set("unity_MatrixInvV", _gl_matrix(identity))
        self.set("unity_MatrixInvVP", _gl_matrix(np.linalg.inv(vp)))
        self.set("_NonJitteredViewProjMatrix", _gl_matrix(vp))
        self.set("_PrevViewProjMatrix", _gl_matrix(vp))
        # x: the mesh has no previous positions; y: motion is wanted (URP's renderer sets 0 for none).
        self.set("unity_MotionVectorsParams", (0.0, 1.0, 0.0, 0.0))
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
        # No bias; z is the light type (URP 17's IsDirectionalLight: 1), the shadow being that of
        # the directional light _LightDirection.
        self.set("_ShadowBias", (0.0, 0.0, 1.0, 0.0))
        self.set("unity_LightShadowBias", (0.0, 0.0, 0.0, 0.0))
        self.set("_LightDirection", (0.0, 1.0, 0.0))
        self.set("_LightPosition", (0.0, 0.0, 0.0))
        self.set("unity_WorldTransformParams", (0.0, 0.0, 0.0, 1.0))
        self.set("SPIRV_Cross_BaseInstance", 0)
        self.set("unity_BaseInstanceID", 0)
        per_instance = [self.instance_values(i) for i in instances]
        for name in per_instance[0]:
            self.set_per_instance(name, [v[name] for v in per_instance])
        matrices = [identity if i.object_to_world is None else np.asarray(i.object_to_world, np.float64).reshape(4, 4)
                    for i in instances]
        placed = self.set_per_instance("unity_ObjectToWorldArray", [_gl_matrix(x) for x in matrices])
        self.set_per_instance("unity_WorldToObjectArray", [_gl_matrix(np.linalg.inv(x)) for x in matrices])
        if not placed and any(np.abs(x - matrices[0]).max() > 0 for x in matrices):
            raise ValueError("instances with different object_to_world need a real library target with "
                             "instancing (the %s library has one unity_ObjectToWorld for all)" % self.library)
        self.set("unity_ObjectToWorld", _gl_matrix(matrices[0]))
        self.set("unity_WorldToObject", _gl_matrix(np.linalg.inv(matrices[0])))
        self.set("unity_MatrixPreviousM", _gl_matrix(matrices[0]))
        self.set_per_instance("unity_PrevObjectToWorldArray", [_gl_matrix(x) for x in matrices])

        vertex_count = m.vertex_count
        copies = afterimage.copies
        ids = np.tile(np.arange(vertex_count, dtype=np.float32), copies)
        copy_index = np.repeat(np.arange(copies, dtype=np.float32), vertex_count)
        uv3 = np.stack([ids, copy_index], axis=1)
        attributes = [name for name in self.program if name.endswith("uv3")]
        buffer_in = ctx.buffer(uv3.tobytes())
        # A stage that reads no vertex input (a pass that draws nothing) gets none.
        content = [(buffer_in, "2f", attributes[0])] if attributes else []
        vao = ctx.vertex_array(self.program, content)
        n = len(uv3) * len(instances)
        stride = sum(size for _, _, size in self.outputs)
        out = ctx.buffer(reserve=n * stride * 4)
        shape = (len(times), len(instances), copies, vertex_count)
        captured = {hlsl: np.zeros(shape + (size,), np.float32) for _, hlsl, size in self.outputs}
        self.fbo.use()
        import moderngl
        for unit, sampler in self.samplers:
            sampler.use(unit)
        for i, t in enumerate(times):
            self.set("_Time", (t / 20.0, t, 2.0 * t, 3.0 * t))
            self.set("_GPUAnimTime", t)
            self.set("_GPUAnimTimePrevious", t if previous_times is None else float(previous_times[i]))
            vao.transform(out, mode=moderngl.POINTS, vertices=len(uv3), instances=len(instances))
            error = ctx.error
            if error != "GL_NO_ERROR":
                raise RuntimeError("transform feedback failed: " + error)
            data = np.frombuffer(out.read(), np.float32).reshape(len(instances), copies, vertex_count, stride)
            start = 0
            for _, hlsl, size in self.outputs:
                captured[hlsl][i] = data[..., start:start + size]
                start += size
        vao.release()
        buffer_in.release()
        out.release()
        clip_space = captured.pop("positionCS")
        positions = clip_space[..., :3] / clip_space[..., 3:4]
        alpha = captured.pop("alpha")[..., 0] if "alpha" in captured else np.ones(shape, np.float32)
        return PlayResult(positions, alpha, captured)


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
    [--pipeline builtin|urp] [--copies N] [--package DIR] [--library TARGET] --out positions.npy

    Writes the decoded object-space positions ``[times, vertices, 3]`` (with ``--copies N``
    above 1: ``[times, copies, vertices, 3]``) as computed by the shader's vertex stage on
    llvmpipe, to exactly the --out file (it must end in .npy, its folder must exist; an
    existing file is replaced).

    --library TARGET compiles the pass against Unity's real shader libraries (urp-10.10.1/gles3,
    urp-10.10.1/vulkan, builtin-2019.4.1/glcore, ...: the URP or Built-in copies in shared/
    beside the checkout, or in $GPUANIM_UNITY_SHARED) instead of the stand-ins that ship with
    the command.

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
    parser = Parser(prog="gpuanim-play", description="\n\n".join(doc[1:5]),
                    epilog="\n\n".join(doc[5:]).replace("::", ":"), formatter_class=argparse.RawDescriptionHelpFormatter)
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
    parser.add_argument("--library", default=None, metavar="TARGET", choices=[t.name for t in TARGETS],
                        help="compile against Unity's real libraries: %s (default: the stand-ins)"
                        % ", ".join(t.name for t in TARGETS))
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
    if args.library is not None:
        target = library_target(args.library)
        if not target.serves(args.pipeline):
            parser.error("argument --library: %s is a %s library; pass --pipeline %s or a %s target"
                         % (target, target.pipeline, target.pipeline, args.pipeline))
        try:
            library_root(target)
        except LibraryError as e:
            fail(2, "argument --library: %s" % e)
    try:
        compiler = Compiler(package=package)
    except ShaderError as e:  # no shaders found, or glslang / SPIRV-Cross missing
        fail(2, str(e))
    with compiler:
        try:
            player = Player(args.bundle, args.clip, args.pipeline, args.mode, args.display, args.pass_name,
                            hardware_blend=not args.no_hardware_blend, compiler=compiler, library=args.library)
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
