"""The package's Shader Graph files (Shaders/ShaderGraph/GPUAnimVertex.shadersubgraph and the
sample's GPUAnimLitGraph.shadergraph), in Shader Graph 7.x's single-JSON format: found, parsed,
with .meta files, equal to Tools~/shadergraph/graphs.py's output; shaped like Unity's own legacy
files (../shared/unity-srp, every version there); a sound graph; the Custom Function's HLSL, the
package's property names and keywords; and the sample wired to the sub graph. The checker
(shadergraph_files.py) is shown to catch broken copies."""
import copy
import importlib.util
import json
import shutil
import subprocess
import sys

import pytest

import shadergraph_files as sg
from gpuanim.shaders import parse_shader
from shadergraph_files import GRAPH, HLSL, LIT_SHADER, REPO_ROOT, SG_SOURCES, SUBGRAPH, T, UNITY_SRP, UNLIT_SHADER

GENERATOR = REPO_ROOT / "Tools~" / "shadergraph" / "graphs.py"
needs_unity = pytest.mark.skipif(not UNITY_SRP.is_dir(),
                                 reason=f"Unity's own Shader Graph files are not at {UNITY_SRP} (../shared/unity-srp)")
needs_sources = pytest.mark.skipif(shutil.which("git") is None or not (SG_SOURCES / "HEAD").is_file(),
                                   reason=f"Shader Graph's C# sources (a git directory of needle-mirror/com.unity.shadergraph) "
                                          f"are not at {SG_SOURCES}; set GPUANIM_SHADERGRAPH_SOURCES")
SUBGRAPH_GUID = "0b10b42edfbb4c048fce2aff6ce10d61"
GRAPH_GUID = "2ce8c00d47cf4754a6273f023f9ce992"
SAMPLE_FOLDER_GUID = "c32fd7c3550a4d8cbe49a096fab17a84"
# Shader Graph versions whose sources name the types (7.7.1: Unity 2019.4 ... 13.0.0: 2022.1).
SG_TAGS = ["7.7.1", "10.10.1", "12.1.0/Unity-2021.2.0b16", "13.0.0"]


def load_generator():
    spec = importlib.util.spec_from_file_location("shadergraph_graphs", GENERATOR)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def unity():
    return sg.UnityLegacy(UNITY_SRP) if UNITY_SRP.is_dir() else None


@pytest.fixture(scope="module")
def files():
    return sg.load_graph(REPO_ROOT / SUBGRAPH), sg.load_graph(REPO_ROOT / GRAPH)


@pytest.fixture(scope="module")
def ctx(unity):
    unlit = parse_shader(REPO_ROOT / UNLIT_SHADER).pass_named("Unlit")
    return sg.Context(hlsl_text=(REPO_ROOT / HLSL).read_text(encoding="utf-8"), hlsl_guid=sg.meta_guid(REPO_ROOT / HLSL),
                      names=sg.package_property_names(REPO_ROOT), lit=sg.shader_properties(REPO_ROOT / LIT_SHADER),
                      unlit_groups=sg.package_groups(unlit), sub_guid=sg.meta_guid(REPO_ROOT / SUBGRAPH),
                      alpha_clip=0.5, unity=unity)


def shipped_graphs():
    return sorted(p for folder in ("Shaders", "Samples~") for ext in ("*.shadergraph", "*.shadersubgraph")
                  for p in (REPO_ROOT / folder).rglob(ext))


# ---------------------------------------------------------------------------------------------
# Files


def test_every_shipped_graph_is_found_parsed_and_has_a_unique_meta():
    found = shipped_graphs()
    assert {SUBGRAPH, GRAPH} <= {p.relative_to(REPO_ROOT) for p in found}, found
    all_guids = {}
    for meta in REPO_ROOT.rglob("*.meta"):
        if any(part.startswith(".") for part in meta.relative_to(REPO_ROOT).parts):
            continue
        all_guids.setdefault(sg.meta_guid(meta.with_suffix("")), []).append(meta)
    for path in found:
        graph = sg.load_graph(path)  # raises GraphError unless a single-JSON graph
        assert graph.nodes and graph.edges, path
        guid = sg.meta_guid(path)
        assert guid and len(all_guids[guid]) == 1, (path, all_guids.get(guid))
    for path, guid in ((SUBGRAPH, SUBGRAPH_GUID), (GRAPH, GRAPH_GUID)):
        assert (REPO_ROOT / (str(path) + ".meta")).read_text(encoding="utf-8") == "fileFormatVersion: 2\nguid: %s\n" % guid
    folder = (REPO_ROOT / "Samples~/Demo/ShaderGraph.meta").read_text(encoding="utf-8")
    assert folder == (REPO_ROOT / "Shaders.meta").read_text(encoding="utf-8").replace(
        sg.meta_guid(REPO_ROOT / "Shaders"), SAMPLE_FOLDER_GUID)


def test_committed_files_are_the_generators_output(tmp_path):
    generator = load_generator()
    first, second = generator.outputs(REPO_ROOT), generator.outputs(REPO_ROOT)
    assert first == second  # deterministic
    assert generator.differences(REPO_ROOT) == [], "run python \"Tools~/shadergraph/graphs.py\""
    # Formatted as Unity's JsonUtility pretty-prints: re-dumping the parsed file gives it back.
    for path in (SUBGRAPH, GRAPH):
        text = (REPO_ROOT / path).read_text(encoding="utf-8")
        assert json.dumps(json.loads(text), indent=4) == text
        for _, _, data in sg.load_graph(REPO_ROOT / path).elements:
            assert json.loads(json.dumps(data, indent=4)) == data
    # --check: 0 on the committed files, 1 once one differs.
    for path in [HLSL, str(HLSL) + ".meta", LIT_SHADER] + list(first):
        (tmp_path / path).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(REPO_ROOT / path, tmp_path / path)
    command = [sys.executable, str(GENERATOR), "--check", "--root", str(tmp_path)]
    assert subprocess.run(command, capture_output=True).returncode == 0
    (tmp_path / GRAPH).write_text((REPO_ROOT / GRAPH).read_text(encoding="utf-8").replace("PBR Master", "PBR  Master"))
    result = subprocess.run(command, capture_output=True, text=True)
    assert result.returncode == 1 and str(GRAPH) in result.stderr


def test_the_files_pass_the_checker(files, ctx):
    sub, graph = files
    assert sg.check(sub, graph, ctx) == []


# ---------------------------------------------------------------------------------------------
# Against Unity's own legacy files


@needs_unity
def test_unitys_legacy_files_are_there_to_compare_with(unity):
    kinds = {g.kind for _, g in unity.graphs}
    versions = {label.split("/")[0] for label, _ in unity.graphs}
    assert kinds == {"graph", "subgraph"} and {"7.7.1", "10.10.1", "17.2.0"} <= versions, versions
    assert unity.multi_json_keywords, "no ShaderKeyword in Unity's SpeedTree8_PBRLit graphs"


@needs_unity
def test_top_level_keys_types_and_key_sets_match_unitys(files, unity):
    sub, graph = files
    assert sg.structure_problems(sub, unity) == []
    assert sg.structure_problems(graph, unity) == []
    # The sub graph's keys are exactly those of Unity's most complete legacy sub graph, in order.
    complete = max((g for _, g in unity.graphs if g.kind == "subgraph"), key=lambda g: len(g.top))
    assert list(sub.top) == list(complete.top) == list(graph.top)


@needs_unity
def test_types_absent_from_unitys_files_are_few_and_documented(files, unity):
    ours = {t for g in files for _, t, _ in g.elements}
    absent = ours - set(unity.paths)
    assert absent == set(sg.ABSENT_FROM_UNITY), absent
    for type_name, (source, sibling) in sg.ABSENT_FROM_UNITY.items():
        assert source.startswith("Editor/") and source.endswith(".cs")
        assert sibling is None or sibling in unity.paths, sibling


@needs_unity
def test_keyword_fields_match_unitys_multi_json_keywords(files, unity):
    sub, graph = files
    assert sub.keywords
    assert sg.keyword_field_problems(sub, unity) == []
    multi = set.union(*[set(k) for _, k in unity.multi_json_keywords]) - sg.JSON_OBJECT_FIELDS
    assert set(sub.keywords[0][1]) - multi == sg.KEYWORD_7_ONLY


@needs_unity
def test_nodes_of_fixed_slots_have_unitys_slots(files, unity):
    for graph in files:
        assert sg.fixed_slot_problems(graph, unity) == []


@needs_unity
def test_guid_hash_is_the_one_unitys_subgraph_nodes_used(unity):
    pairs = [(g, i) for _, graph in unity.graphs for n in graph.nodes_of(T + "SubGraphNode")
             for g, i in zip(n.data["m_PropertyGuids"], n.data["m_PropertyIds"])]
    assert pairs and all(sg.guid_hash(g) == i for g, i in pairs), pairs
    assert unity.subgraph_file_ids() == {-5475051401550479605}


@needs_sources
def test_our_type_names_resolve_in_every_shader_graph_version(files):
    """Each type name a file uses names a class of Shader Graph (in its namespace, or as one of its
    FormerName attributes) in 7.7.1, 10.10.1, 12.1.0 and 13.0.0, so each version can read it."""
    names = sorted({t for g in files for _, t, _ in g.elements if t.startswith(T)})
    missing = []
    for tag in SG_TAGS:
        for name in names:
            short = name[len(T):]
            former = subprocess.run(["git", "--git-dir", str(SG_SOURCES), "grep", "-l", "-F",
                                     'FormerName("%s")' % name, tag, "--", "Editor"], capture_output=True, text=True).stdout
            if former.strip():
                continue
            listed = subprocess.run(["git", "--git-dir", str(SG_SOURCES), "grep", "-l", "-E", r"\bclass %s\b" % short, tag,
                                     "--", "Editor"], capture_output=True, text=True).stdout.split()
            if not any(namespace_of(tag, f.split(":", 1)[1]) == "UnityEditor.ShaderGraph" for f in listed):
                missing.append((tag, name))
    assert missing == []
    for type_name, (source, _) in sg.ABSENT_FROM_UNITY.items():
        text = subprocess.run(["git", "--git-dir", str(SG_SOURCES), "show", "7.7.1:" + source],
                              capture_output=True, text=True).stdout
        assert "class %s" % type_name[len(T):] in text, (type_name, source)


def namespace_of(tag, path):
    """The first namespace a source file declares at a tag."""
    text = subprocess.run(["git", "--git-dir", str(SG_SOURCES), "show", "%s:%s" % (tag, path)],
                          capture_output=True, text=True).stdout
    return next((line.split()[1] for line in text.splitlines() if line.startswith("namespace ")), None)


# ---------------------------------------------------------------------------------------------
# The graphs themselves


def test_graph_integrity(files):
    for graph in files:
        assert sg.integrity_problems(graph) == []


def test_custom_function_is_the_packages_hlsl(files, ctx):
    sub, _ = files
    functions = sub.nodes_of(T + "CustomFunctionNode")
    assert len(functions) == 1
    assert functions[0].data["m_FunctionName"] == "GPUAnimShaderGraph"
    assert functions[0].data["m_FunctionSource"] == "a41f8fc3b6b14b45ac1c1e53eb60f894" == ctx.hlsl_guid
    assert sg.custom_function_problems(sub, ctx.hlsl_text, ctx.hlsl_guid) == []
    # Both overloads of each precision parse (Texture2D + SamplerState, and UnityTexture2D).
    for precision in ("float", "half"):
        overloads = sg.hlsl_overloads(ctx.hlsl_text, "GPUAnimShaderGraph_" + precision)
        assert len(overloads) == 2 and [len(o) for o in overloads] == [25, 24], overloads


def test_property_references_are_the_packages_names(files, ctx):
    sub, graph = files
    for g in files:
        assert sg.property_problems(g, ctx.names, ctx.lit, LIT_SHADER.name) == []
    references = [d["m_OverrideReferenceName"] for _, d in sub.properties]
    assert len(references) == 17
    # Every one a ShaderPropertyNames constant but _HardwareBlend, which only the material
    # inspector names (GPUAnimShaderGUI); ShaderPropertyNames.cs lacks it.
    assert {r for r in references if not ctx.names[r].startswith("ShaderPropertyNames.")} <= {"_HardwareBlend"}
    assert [d["m_OverrideReferenceName"] for _, d in graph.properties] == references + ["_MainTex", "_Color"]


def test_keywords_are_the_unlit_passs_keyword_groups(files, ctx):
    sub, graph = files
    assert sg.keyword_problems(sub, ctx.unlit_groups, UNLIT_SHADER.name) == []
    assert [o[0] for _, o in sg.keyword_pragmas(sub)] == ["_PLAY_LOOP", "_DISPLAY_NORMAL", "_PRECISION_RGB24"]
    assert [p for p, _ in ctx.unlit_groups] == ["multi_compile_local", "multi_compile_local", "shader_feature_local"]
    assert not graph.keywords


def test_subgraph_wiring(files):
    sub, _ = files
    assert sg.subgraph_wiring_problems(sub) == []
    assert sub.top["m_Path"] == "GPU Anim Baker"


def test_sample_graph_uses_the_subgraph(files, ctx):
    sub, graph = files
    assert sg.subgraph_node_problems(graph, sub, ctx.sub_guid, "GPUAnimVertex") == []
    assert sg.sample_wiring_problems(graph, ["Position", "Normal", "Tangent", "Alpha"], 0.5) == []


def test_sample_shader_name():
    graph = sg.load_graph(REPO_ROOT / GRAPH)
    assert sg.shader_name(graph) == "GPUAnimBaker/Shader Graph/GPUAnimLitGraph"


# ---------------------------------------------------------------------------------------------
# The checker catches mistakes


def function_node(g):
    return g.nodes_of(T + "CustomFunctionNode")[0]


def rename_function(sub, graph):
    function_node(sub).data["m_FunctionName"] = "GPUAnimShaderGraphX"
    return ["GPUAnimShaderGraphX_float", "GPUAnimShaderGraphX_half"]


def rename_reference(sub, graph):
    for _, data in sub.properties:
        if data["m_OverrideReferenceName"] == "_AnimStep":
            data["m_OverrideReferenceName"] = "_AnimStepX"
    return ["_AnimStepX"]


def change_slot_id(sub, graph):
    function_node(sub).slot_named("SamplerParams").data["m_Id"] = 55
    return ["slot 5 of CustomFunctionNode 'Custom Function'", "[0, 1, 2, 3, 4, 55,"]


def edge_from_missing_node(sub, graph):
    graph.edges.append(sg.Edge("deadbeef-0000-4000-8000-000000000000", 0, graph.nodes_of(T + "PBRMasterNode")[0].guid, 6))
    return ["deadbeef-0000-4000-8000-000000000000"]


def rename_keyword_entry(sub, graph):
    sub.keywords[0][1]["m_Entries"][2]["referenceName"] = "PING_PONG"
    return ["_PLAY_PING_PONG", "_PLAY_PINGPONG"]


def change_property_id(sub, graph):
    node = graph.nodes_of(T + "SubGraphNode")[0]
    node.data["m_PropertyIds"][0] += 1
    return ["m_PropertyIds"]


def drop_graph_property(sub, graph):
    graph.properties = [p for p in graph.properties if p[1]["m_OverrideReferenceName"] != "_AnimFade"]
    return ["_AnimFade"]


def swap_uv_channel(sub, graph):
    sub.nodes_of(T + "UVNode")[0].data["m_OutputChannel"] = 0
    return ["UV3", "channel 2"]


def wrong_hlsl_type(sub, graph):
    slot = function_node(sub).slot_named("AnimLength")
    slot.type = T + "Vector4MaterialSlot"
    return ["AnimLength", "float4 AnimLength"]


def unknown_type(sub, graph):
    sub.elements.append(("node", T + "MadeUpNode", {"m_Name": "Made Up"}))
    return ["MadeUpNode"]


MUTATIONS = [rename_function, rename_reference, change_slot_id, edge_from_missing_node, rename_keyword_entry,
             change_property_id, drop_graph_property, swap_uv_channel, wrong_hlsl_type, unknown_type]


@pytest.mark.parametrize("mutate", MUTATIONS, ids=[m.__name__ for m in MUTATIONS])
def test_the_checker_reports_a_broken_copy(files, ctx, mutate):
    if mutate is unknown_type and (ctx.unity is None or not ctx.unity.found):
        pytest.skip(f"Unity's own Shader Graph files are not at {UNITY_SRP}")
    sub, graph = copy.deepcopy(files)
    expected = mutate(sub, graph)
    found = "\n".join(sg.check(sub, graph, ctx))
    assert found, mutate.__name__
    for text in expected:
        assert text in found, (text, found)
