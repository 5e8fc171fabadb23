"""The package's shaders: every keyword variant compiles (glslang) and cross-compiles to
GLSL 3.30 and GLSL ES 3.00 (SPIRV-Cross, re-validated), and the sources keep the rules:
shader model 3.0, no SV_VertexID, a stateless decode include, SRP Batcher-ready URP inputs."""
import re
import shutil
from concurrent.futures import ThreadPoolExecutor

import pytest

import conftest
from gpuanim.shaders import REPO_ROOT, SHADER_FILES, SHADERS, Compiler, parse_shader, variants

pytestmark = pytest.mark.skipif(shutil.which("glslangValidator") is None,
                                reason="glslang is not installed; run bash .ci/setup")

# Properties that only set render state; no shader code reads them.
RENDER_STATE = {"_SrcBlend", "_DstBlend", "_ZWrite", "_Cull", "_ColorMask"}


def properties(shader_text):
    """(name, type) of every entry in a ShaderLab Properties block."""
    block = shader_text[shader_text.index("Properties"):shader_text.index("SubShader")]
    return re.findall(r"^\s*(?:\[[^\]]*\]\s*)*(_\w+)\s*\(\s*\"[^\"]*\"\s*,\s*(\w+)", block, re.M)


def test_every_variant_compiles_for_both_targets(tmp_path):
    compiler = Compiler(tmp_path)
    jobs, lines = [], []
    for pipeline, path in SHADER_FILES.items():
        for shader_pass in parse_shader(path).passes:
            for stage in ("vert", "frag"):
                combos = variants(compiler, shader_pass, stage)
                lines.append("%s %s %s: %d variants" % (pipeline, shader_pass.name, stage, len(combos)))
                jobs += [(shader_pass, stage, c) for c in combos]

    def compile_one(job):
        shader_pass, stage, keywords = job
        spirv = compiler.spirv(shader_pass, stage, keywords)
        return compiler.glsl(spirv, "330", stage), compiler.glsl(spirv, "300es", stage)

    with ThreadPoolExecutor(4) as pool:
        outputs = list(pool.map(compile_one, jobs))
    assert len(outputs) == len(jobs) > 600
    assert all(o[0].startswith("#version 330") and o[1].startswith("#version 300 es") for o in outputs)
    conftest.MEASUREMENTS.extend(lines)
    conftest.MEASUREMENTS.append("shader variants: %d compiled to SPIR-V, GLSL 330 and GLSL ES 300" % len(jobs))


@pytest.mark.parametrize("pipeline", sorted(SHADER_FILES))
def test_every_program_targets_shader_model_3(pipeline):
    shader = parse_shader(SHADER_FILES[pipeline])
    assert shader.passes
    for shader_pass in shader.passes:
        assert shader_pass.target == "3.0", shader_pass.name
        assert {"vert", "frag"} <= set(shader_pass.entry), shader_pass.name
        assert "multi_compile_instancing" in [g.pragma for g in shader_pass.groups], shader_pass.name


def test_no_shader_uses_sv_vertexid():
    for path in SHADERS.iterdir():
        if path.suffix in (".shader", ".hlsl", ".cginc"):
            assert "SV_VertexID" not in path.read_text(), path.name


def test_decode_include_is_stateless():
    text = (SHADERS / "GPUAnimDecode.hlsl").read_text()
    assert "#include" not in text
    code = re.sub(r"//.*", "", text)
    # At global scope only macros, structs and functions: no uniforms, no textures, no cbuffers.
    depth, globals_ = 0, []
    for line in code.splitlines():
        if depth == 0 and re.match(r"\s*(uniform|cbuffer|sampler2D|Texture2D|float\d?|half\d?)\s+\w+\s*(;|=|\[)", line):
            globals_.append(line)
        depth += line.count("{") - line.count("}")
    assert globals_ == []
    assert text.count("#ifndef GPUANIMBAKER_DECODE_HLSL") == 1


def test_both_shaders_have_the_same_properties():
    builtin = properties(SHADER_FILES["builtin"].read_text())
    urp = properties(SHADER_FILES["urp"].read_text())
    assert builtin == urp and len(builtin) > 15


def test_urp_material_properties_are_all_in_unity_per_material():
    text = (SHADERS / "GPUAnimUnlitURPInput.hlsl").read_text()
    cbuffer = text[text.index("CBUFFER_START(UnityPerMaterial)"):text.index("CBUFFER_END")]
    declared = set(re.findall(r"\b(_\w+);", cbuffer))
    for name, kind in properties(SHADER_FILES["urp"].read_text()):
        if name in RENDER_STATE:
            continue
        if kind == "2D":  # a texture, outside the cbuffer: sampler2D or Core's TEXTURE2D macros
            assert re.search(r"(\bsampler2D\s+%s;|\bTEXTURE2D(_FLOAT|_HALF)?\(%s\);)" % (name, name), text), name
            continue
        assert name in declared, "%s is not in UnityPerMaterial" % name
    assert "_MainTex_ST" in declared and "_AnimMap_TexelSize" in declared
    # One CBUFFER, in the input file every pass includes.
    passes = SHADER_FILES["urp"].read_text().count("#include \"Packages/com.gpuanimbaker.baker/Shaders/GPUAnimUnlitURPInput.hlsl\"")
    assert passes == len(parse_shader(SHADER_FILES["urp"]).passes)
    for path in SHADERS.glob("GPUAnimUnlitURP*Pass.hlsl"):
        assert "CBUFFER_START" not in path.read_text(), path.name


def test_names_shared_with_the_baker_exist_in_the_shaders():
    names = (REPO_ROOT / "Runtime" / "Core" / "ShaderPropertyNames.cs").read_text()
    constants = re.findall(r'const string \w+ = "(_\w+)"', names)
    # The names only shaders that light with baked normals declare (ShaderPropertyNames.NormalsOnly).
    normals_only = re.search(r"NormalsOnly\s*=\s*\{([^}]*)\}", names).group(1)
    normals_only = {dict(re.findall(r'const string (\w+) = "(_\w+)"', names))[c.strip()] for c in normals_only.split(",")}
    assert normals_only == {"_AnimNormalMap"}
    constants = [c for c in constants if c not in normals_only]
    # The precision keywords are the position encodings' (one table: Runtime/Core/MapEncoding.cs).
    encodings = (REPO_ROOT / "Runtime" / "Core" / "MapEncoding.cs").read_text()
    keywords = re.findall(r'StreamKind\.Position, "\w+", "(_PRECISION_\w+)"', encodings)
    assert constants and len(keywords) == 4
    for pipeline, path in SHADER_FILES.items():
        declared = {name for name, _ in properties(path.read_text())}
        assert set(constants) <= declared, pipeline
        for keyword in keywords:
            assert keyword in path.read_text(), (pipeline, keyword)


@pytest.mark.parametrize("pipeline", sorted(SHADER_FILES))
def test_custom_editor_is_the_packages_shader_gui(pipeline):
    editor = re.search(r'CustomEditor\s+"([\w.]+)"', SHADER_FILES[pipeline].read_text()).group(1)
    namespace, _, name = editor.rpartition(".")
    source = (REPO_ROOT / "Editor" / (name + ".cs")).read_text()
    assert "namespace %s" % namespace in source and "class %s : ShaderGUI" % name in source


def test_the_stand_ins_decide_instancing_like_unity(tmp_path):
    """INSTANCING_ON (never UNITY_INSTANCING_ENABLED from the harness) at the pass's target 3.0
    is compiled at 3.5, and the stand-in enables instancing from it: the per-instance
    properties move to the instancing buffer."""
    from gpuanim.shaders import SHORTCUTS
    from gpuanim.unitylib import INSTANCING_KEYWORD
    assert SHORTCUTS["multi_compile_instancing"] == ["", INSTANCING_KEYWORD] == ["", "INSTANCING_ON"]
    compiler = Compiler(tmp_path)
    shader_pass = parse_shader(SHADER_FILES["builtin"]).pass_named("Unlit")
    base = [g.options[0] for g in shader_pass.groups]
    on = [INSTANCING_KEYWORD if g.pragma == "multi_compile_instancing" else g.options[0] for g in shader_pass.groups]
    text = compiler.source(shader_pass, on, "vert")
    assert "#define SHADER_TARGET 35" in text and "#define UNITY_INSTANCING_ENABLED" not in text
    blocks = lambda keywords: {u["name"] for u in compiler.reflect(compiler.spirv(shader_pass, "vert", keywords))["ubos"]}
    assert "UnityInstancing_GPUAnimInstance" in blocks(on) and "UnityInstancing_GPUAnimInstance" not in blocks(base)
