"""Compile the package's Unity shaders offline: ShaderLab parsing, keyword variants,
glslang (HLSL to SPIR-V) and SPIRV-Cross (to GLSL 330 and GLSL ES 3.00).

Unity's own shader includes are replaced by test-only stubs in ``Tools~/shaders/include``;
the package itself is reachable as ``Packages/com.gpuanimbaker.baker`` like in Unity.
"""
import hashlib
import itertools
import json
import os
import re
import shutil
import subprocess
import tempfile
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

REPO_ROOT = Path(__file__).resolve().parents[3]
SHADERS = REPO_ROOT / "Shaders"
STUB_INCLUDES = REPO_ROOT / "Tools~" / "shaders" / "include"
PACKAGE_NAME = json.loads((REPO_ROOT / "package.json").read_text())["name"]

# The shaders of the package, by pipeline.
SHADER_FILES = {"builtin": SHADERS / "GPUAnimUnlit.shader", "urp": SHADERS / "GPUAnimUnlitURP.shader"}

# Engine keyword sets behind Unity's multi_compile shortcuts ("" = keyword off).
SHORTCUTS = {
    "multi_compile_instancing": ["", "UNITY_INSTANCING_ENABLED"],
    "multi_compile_fog": ["", "FOG_LINEAR", "FOG_EXP", "FOG_EXP2"],
    "multi_compile_shadowcaster": ["SHADOWS_DEPTH", "SHADOWS_CUBE"],
}

STAGES = {"vert": "vertex", "frag": "fragment"}


class ShaderError(Exception):
    """A shader failed to compile, validate or cross-compile; the message holds the tool output."""


@dataclass
class KeywordGroup:
    """One ``#pragma`` keyword set: the options of which exactly one is on ("" = none)."""

    pragma: str
    options: List[str]

    @property
    def engine(self) -> bool:
        """Set by Unity (instancing, fog, shadows) rather than by the material."""
        return not self.pragma.startswith("shader_feature")


@dataclass
class ShaderPass:
    name: str
    program: str
    entry: Dict[str, str]
    groups: List[KeywordGroup]
    target: Optional[str]
    cg: bool


@dataclass
class Shader:
    path: Path
    name: str
    passes: List[ShaderPass] = field(default_factory=list)

    def pass_named(self, name: str) -> ShaderPass:
        for p in self.passes:
            if p.name == name:
                return p
        raise KeyError("%s has no pass %r (passes: %s)" % (self.path.name, name, [p.name for p in self.passes]))


PROGRAM = re.compile(r"(CGPROGRAM|HLSLPROGRAM)(.*?)(ENDCG|ENDHLSL)", re.S)
PASS_NAME = re.compile(r'Name\s+"([^"]+)"')


def parse_shader(path: Path) -> Shader:
    """The passes of a ShaderLab file, with their programs, entry points and keyword groups."""
    text = Path(path).read_text()
    name = re.search(r'Shader\s+"([^"]+)"', text).group(1)
    shader = Shader(Path(path), name)
    starts = [m.start() for m in re.finditer(r"\bPass\s*\{", text)]
    for i, start in enumerate(starts):
        block = text[start:starts[i + 1] if i + 1 < len(starts) else len(text)]
        program = PROGRAM.search(block)
        pass_name = PASS_NAME.search(block)
        entry, groups, target = {}, [], None
        for line in program.group(2).splitlines():
            words = line.split()
            if len(words) < 2 or words[0] != "#pragma":
                continue
            kind = words[1]
            if kind in ("vertex", "fragment"):
                entry["vert" if kind == "vertex" else "frag"] = words[2]
            elif kind == "target":
                target = words[2]
            elif kind in SHORTCUTS:
                groups.append(KeywordGroup(kind, list(SHORTCUTS[kind])))
            elif kind.startswith("multi_compile") or kind.startswith("shader_feature"):
                options = ["" if w == "_" else w for w in words[2:]]
                groups.append(KeywordGroup(kind, options))
        shader.passes.append(ShaderPass(pass_name.group(1) if pass_name else "pass%d" % i, program.group(2),
                                        entry, groups, target, program.group(1) == "CGPROGRAM"))
    return shader


class Compiler:
    """Compiles pass stages for keyword sets, caching by source hash."""

    def __init__(self, work: Optional[Path] = None):
        for tool in ("glslangValidator", "spirv-val", "spirv-cross"):
            if shutil.which(tool) is None:
                raise ShaderError("%s is not installed; run bash .ci/setup" % tool)
        self.work = Path(work or tempfile.mkdtemp(prefix="gpuanim-shaders-"))
        packages = self.work / "include" / "Packages"
        packages.mkdir(parents=True, exist_ok=True)
        link = packages / PACKAGE_NAME
        if not link.exists():
            link.symlink_to(REPO_ROOT, target_is_directory=True)
        self.cache: Dict[str, bytes] = {}

    def source(self, shader_pass: ShaderPass, keywords: Sequence[str]) -> str:
        defines = "".join("#define %s 1\n" % k for k in sorted(set(keywords)) if k)
        return defines + "#line 1\n" + shader_pass.program

    def spirv(self, shader_pass: ShaderPass, stage: str, keywords: Sequence[str]) -> bytes:
        """SPIR-V of a stage ("vert" or "frag") for a keyword set; validated with spirv-val."""
        text = self.source(shader_pass, keywords)
        key = hashlib.sha1((stage + shader_pass.entry[stage] + text).encode()).hexdigest()
        if key in self.cache:
            return self.cache[key]
        unique = key + "-" + uuid.uuid4().hex[:8]
        src = self.work / (unique + ".hlsl")
        out = self.work / (unique + ".spv")
        src.write_text(text)
        run(["glslangValidator", "-D", "-V", "-S", stage, "-e", shader_pass.entry[stage], "--hlsl-dx9-compatible",
             "-I" + str(STUB_INCLUDES), "-I" + str(self.work / "include"), "-I" + str(SHADERS), str(src),
             "-o", str(out)], "glslang: %s %s %s" % (shader_pass.name, stage, " ".join(k for k in keywords if k)))
        run(["spirv-val", str(out)], "spirv-val")
        self.cache[key] = out.read_bytes()
        return self.cache[key]

    def glsl(self, spirv: bytes, target: str, stage: str) -> str:
        """Cross-compiles SPIR-V to "330" (GLSL 3.30 core) or "300es" (GLSL ES 3.00), then
        validates the result with glslang."""
        # Unique names: variants with equal SPIR-V may be cross-compiled at once on threads.
        key = uuid.uuid4().hex
        spv = self.work / (key + ".spv")
        spv.write_bytes(spirv)
        flags = ["--version", "330", "--no-es"] if target == "330" else ["--version", "300", "--es"]
        text = run(["spirv-cross", str(spv), "--glsl-emit-ubo-as-plain-uniforms", "--no-support-nonzero-baseinstance"] + flags, "spirv-cross " + target)
        out = self.work / ("%s.%s.%s" % (key, target, stage))
        out.write_text(text)
        run(["glslangValidator", "-S", stage, str(out)], "glslang validate GLSL " + target)
        return text


def run(command: List[str], what: str) -> str:
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise ShaderError("%s failed:\n%s%s" % (what, result.stdout[-4000:], result.stderr[-4000:]))
    return result.stdout


def relevant_groups(compiler: Compiler, shader_pass: ShaderPass, stage: str) -> List[KeywordGroup]:
    """The keyword groups whose options change a stage's SPIR-V (Unity strips the rest for
    that stage as identical variants). Each option is tried against the default set."""
    base = [g.options[0] for g in shader_pass.groups]
    reference = compiler.spirv(shader_pass, stage, base)
    relevant = []
    for i, group in enumerate(shader_pass.groups):
        for option in group.options[1:]:
            keywords = list(base)
            keywords[i] = option
            if compiler.spirv(shader_pass, stage, keywords) != reference:
                relevant.append(group)
                break
    return relevant


def variants(compiler: Compiler, shader_pass: ShaderPass, stage: str) -> List[Tuple[str, ...]]:
    """Every keyword combination a stage can be compiled with, stage-irrelevant groups left at
    their first option: the full product of the package's own keywords and instancing, and
    each other engine keyword option (fog, shadow-caster kinds, punctual shadows) on its own."""
    groups = relevant_groups(compiler, shader_pass, stage)
    full = [g for g in groups if not g.engine or g.pragma == "multi_compile_instancing"]
    extra = [g for g in groups if g not in full]
    base = {id(g): g.options[0] for g in shader_pass.groups}
    combos = []
    for choice in itertools.product(*[g.options for g in full]):
        picked = dict(base)
        picked.update({id(g): o for g, o in zip(full, choice)})
        combos.append(tuple(picked[id(g)] for g in shader_pass.groups))
        if choice == tuple(g.options[0] for g in full):
            for group in extra:
                for option in group.options[1:]:
                    alt = dict(picked)
                    alt[id(group)] = option
                    combos.append(tuple(alt[id(g)] for g in shader_pass.groups))
    return combos
