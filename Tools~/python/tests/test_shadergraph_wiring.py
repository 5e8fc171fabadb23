"""The manual's Shader Graph wiring picture (Tools~/shadergraph/wiring.py) follows the sub graph.

The sub graph node it draws has the sub graph's properties as inputs, and those are the hand-written
shaders' material properties by name, so a graph's blackboard uses the names the bake,
GPUAnimMaterials and GPUAnimPlayer write; the committed picture is the one the script draws.
"""
import importlib.util
import re
from pathlib import Path

from PIL import Image, ImageChops

ROOT = Path(__file__).resolve().parents[3]
PICTURE = ROOT / "Documentation~" / "images" / "shader-graph-wiring.png"


def load_wiring():
    spec = importlib.util.spec_from_file_location("wiring", ROOT / "Tools~" / "shadergraph" / "wiring.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


wiring = load_wiring()

# The sub graph's inputs, in order: the material properties it reads.
PROPERTIES = ["_AnimMap", "_AnimMapLow", "_AnimNormalMap", "_SamplerParams", "_SamplerScale", "_AnimClip",
              "_AnimLength", "_AnimTime", "_AnimFade", "_AnimClipFrom", "_AnimTimeFrom", "_CopyCount", "_FadeStep",
              "_AnimStep", "_OffsetStep", "_HardwareBlend", "_HasAnimNormals"]


def ports():
    return wiring.node_ports(wiring.SUB_GRAPH.read_text(encoding="utf-8"))


def test_the_node_has_the_material_properties_as_inputs():
    inputs, _ = ports()
    assert ["_" + name for name, _ in inputs] == PROPERTIES


def test_every_input_is_a_property_of_the_hand_written_lit_shader():
    text = (ROOT / "Shaders" / "GPUAnimLitURP.shader").read_text(encoding="utf-8")
    block = text[text.index("Properties"):]
    declared = set(re.findall(r"^\s*(?:\[[^\]]*\]\s*)*(_\w+)\s*\(", block, re.M))
    assert set(PROPERTIES) <= declared, sorted(set(PROPERTIES) - declared)


def test_the_outputs_go_to_the_vertex_and_fragment_stages():
    inputs, outputs = ports()
    assert [name for name, _ in outputs] == ["Position", "Normal", "Tangent", "Alpha"]
    assert all(kind in wiring.TYPES for _, kind in inputs + outputs)
    assert {wiring.TARGETS[name][0] for name, _ in outputs} == {"Vertex", "Fragment"}


def test_the_picture_is_drawn_at_the_manuals_size(tmp_path):
    out = tmp_path / "wiring.png"
    assert wiring.main(["--out", str(out)]) == 0
    with Image.open(out) as fresh, Image.open(PICTURE) as committed:
        assert fresh.size == committed.size
        assert ImageChops.difference(fresh.convert("RGB"), committed.convert("RGB")).getbbox() is None, \
            "the committed picture is out of date: run Tools~/shadergraph/wiring.py --out " + str(PICTURE)
