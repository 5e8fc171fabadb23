"""Draws the manual's Shader Graph wiring picture (Documentation~/images/shader-graph-wiring.png).

The GPUAnimVertex sub graph node in a graph's vertex stage: the material properties on its inputs,
its Position, Normal and Tangent on the vertex stage, its Alpha on the fragment stage's Alpha.
The ports are read from the sub graph itself (Shaders/ShaderGraph/GPUAnimVertex.shadersubgraph: its
properties and its output node's slots), so the picture follows the file Shader Graph imports. Pillow only; its built-in font.

Usage, from the repository root::

    .venv/bin/python "Tools~/shadergraph/wiring.py" --out "Documentation~/images/shader-graph-wiring.png"
"""

import argparse
import json
import sys
from pathlib import Path
from typing import List, Tuple

from PIL import Image, ImageDraw, ImageFont

ROOT = Path(__file__).resolve().parents[2]
SUB_GRAPH = ROOT / "Shaders" / "ShaderGraph" / "GPUAnimVertex.shadersubgraph"

# Inputs the sub graph feeds itself: the UV node on channel UV2 (the mesh's uv3, TEXCOORD2), the
# object-space Normal Vector and Tangent Vector nodes, and the map's sampler state.
INNER_INPUTS = {"UV3": "UV node, channel UV2 (uv3: vertex id, copy index)",
                "BindNormal": "Normal Vector node, Object space",
                "BindTangent": "Tangent Vector node, Object space",
                "MapSampler": "a bilinear sampler (the one-fetch frame blend only)"}

# Shader Graph's port types and colours (its own palette).
TYPES = {"Texture2D": ("Texture2D", (255, 139, 139)), "float4": ("Vector 4", (251, 203, 244)),
         "float3": ("Vector 3", (246, 255, 154)), "float": ("Float", (132, 228, 231))}

# Where each output goes, in a Unity 6 master stack (the Shader Graph 7 PBR Master's name after it).
TARGETS = {"Position": ("Vertex", "Position (Vertex Position)"),
           "Normal": ("Vertex", "Normal (Vertex Normal)"),
           "Tangent": ("Vertex", "Tangent (Vertex Tangent)"),
           "Alpha": ("Fragment", "Alpha")}

BACKGROUND, INK, MUTED = (38, 38, 38), (230, 230, 230), (160, 160, 160)
NODE, HEADER, WIRE = (58, 58, 58), (78, 78, 78), (200, 200, 200)
SCALE = 2  # drawn at twice the size, then halved: smooth edges without anti-aliasing support


# The sub graph's serialized types as the picture names them (Shader Graph's port names).
PROPERTY_TYPES = {"UnityEditor.ShaderGraph.TextureShaderProperty": "Texture2D",
                  "UnityEditor.ShaderGraph.Vector4ShaderProperty": "float4",
                  "UnityEditor.ShaderGraph.Vector1ShaderProperty": "float"}
SLOT_TYPES = {"UnityEditor.ShaderGraph.Vector3MaterialSlot": "float3",
              "UnityEditor.ShaderGraph.Vector1MaterialSlot": "float"}


def node_ports(text: str) -> Tuple[List[Tuple[str, str]], List[Tuple[str, str]]]:
    """(inputs, outputs) of the sub graph node, each (name, type), from the sub graph file's text: its
    blackboard properties in order (named by reference, less the underscore, as the node shows the
    custom function's parameters) and its output node's slots."""
    graph = json.loads(text)
    inputs, outputs = [], []
    for element in graph["m_SerializedProperties"]:
        data = json.loads(element["JSONnodeData"])
        inputs.append((data["m_OverrideReferenceName"].lstrip("_"), PROPERTY_TYPES[element["typeInfo"]["fullName"]]))
    for element in graph["m_SerializableNodes"]:
        if element["typeInfo"]["fullName"] == "UnityEditor.ShaderGraph.SubGraphOutputNode":
            for slot in json.loads(element["JSONnodeData"])["m_SerializableSlots"]:
                data = json.loads(slot["JSONnodeData"])
                outputs.append((data["m_DisplayName"], SLOT_TYPES[slot["typeInfo"]["fullName"]]))
    if not inputs or not outputs:
        raise ValueError("the sub graph has no properties or no outputs")
    return inputs, outputs


def font(size: int) -> ImageFont.ImageFont:
    return ImageFont.load_default(size=size * SCALE)


def draw_picture(inputs, outputs) -> Image.Image:
    width, row = 1240, 26
    top = 96
    height = top + row * len(inputs) + 140
    s = SCALE
    image = Image.new("RGB", (width * s, height * s), BACKGROUND)
    d = ImageDraw.Draw(image)

    def text(x, y, value, size=13, fill=INK, anchor="la"):
        d.text((x * s, y * s), value, fill=fill, font=font(size), anchor=anchor)

    def box(x0, y0, x1, y1, fill, radius=6, outline=None):
        d.rounded_rectangle((x0 * s, y0 * s, x1 * s, y1 * s), radius * s, fill=fill, outline=outline, width=s)

    def dot(x, y, colour):
        d.ellipse(((x - 4) * s, (y - 4) * s, (x + 4) * s, (y + 4) * s), fill=colour)

    def wire(x0, y0, x1, y1, colour):
        # A smooth step, as Shader Graph draws its edges.
        points = []
        for k in range(33):
            t = k / 32
            u = t * t * (3 - 2 * t)
            points.append(((x0 + (x1 - x0) * t) * s, (y0 + (y1 - y0) * u) * s))
        d.line(points, fill=colour, width=2 * s)

    text(24, 18, "GPUAnimVertex in a graph's vertex stage", 18)
    text(24, 44, "Property nodes (the package's reference names) on the sub graph's inputs; Position, Normal and "
                 "Tangent (object space) on the vertex stage, Alpha on the fragment stage.", 12, MUTED)

    # The property nodes and the sub graph node.
    pill_x0, pill_x1 = 24, 214
    node_x0, node_x1 = 300, 640
    node_top = top - 30
    node_bottom = top + row * len(inputs) + 110
    box(node_x0, node_top, node_x1, node_bottom, NODE)
    box(node_x0, node_top, node_x1, node_top + 26, HEADER)
    text(node_x0 + 12, node_top + 6, "GPUAnimVertex (Sub Graph)", 14)
    for i, (name, kind) in enumerate(inputs):
        y = top + row * i + 10
        label, colour = TYPES[kind]
        box(pill_x0, y - 10, pill_x1, y + 10, NODE, 10)
        dot(pill_x1 - 10, y, colour)
        text(pill_x0 + 12, y, "_" + name, 12, anchor="lm")
        text(pill_x1 - 20, y, label, 10, MUTED, anchor="rm")
        wire(pill_x1 - 10, y, node_x0 + 10, y, colour)
        dot(node_x0 + 10, y, colour)
        text(node_x0 + 20, y, name, 12, anchor="lm")
    inside_y = top + row * len(inputs) + 6
    text(node_x0 + 12, inside_y, "Inside: the Custom Function GPUAnimShaderGraph (File mode),", 10, MUTED)
    text(node_x0 + 12, inside_y + 15, "its other inputs fed by the sub graph itself:", 10, MUTED)
    for k, name in enumerate(("UV3", "BindNormal", "BindTangent", "MapSampler")):
        text(node_x0 + 24, inside_y + 31 + k * 15, "%s: %s" % (name, INNER_INPUTS[name]), 10, MUTED)

    # The graph's stages.
    stage_x0, stage_x1 = 840, 1216
    stage_y = {"Vertex": top - 30, "Fragment": top + row * 7}
    slots = {"Vertex": ["Position (Vertex Position)", "Normal (Vertex Normal)", "Tangent (Vertex Tangent)"],
             "Fragment": ["Base Color (Albedo)", "Alpha", "Alpha Clip Threshold"]}
    slot_y = {}
    for stage, names in slots.items():
        y0 = stage_y[stage]
        box(stage_x0, y0, stage_x1, y0 + 26 + row * len(names) + 8, NODE)
        box(stage_x0, y0, stage_x1, y0 + 26, HEADER)
        text(stage_x0 + 12, y0 + 6, stage, 14)
        for k, name in enumerate(names):
            y = y0 + 26 + row * k + 17
            slot_y[name] = y
            text(stage_x0 + 24, y, name, 12, anchor="lm")
    for i, (name, kind) in enumerate(outputs):
        y = top + row * i + 10
        label, colour = TYPES[kind]
        text(node_x1 - 20, y, name, 12, anchor="rm")
        dot(node_x1 - 10, y, colour)
        stage, slot = TARGETS[name]
        wire(node_x1 - 10, y, stage_x0 + 12, slot_y[slot], colour)
        dot(stage_x0 + 12, slot_y[slot], colour)
    # What the graph's own nodes feed.
    colour_y, clip_y = slot_y["Base Color (Albedo)"], slot_y["Alpha Clip Threshold"]
    box(650, colour_y - 10, 766, colour_y + 10, NODE, 10)
    text(660, colour_y, "_MainTex x _Color", 10, anchor="lm")
    wire(766, colour_y, stage_x0 + 12, colour_y, TYPES["float3"][1])
    dot(stage_x0 + 12, colour_y, TYPES["float3"][1])
    box(740, clip_y - 10, 800, clip_y + 10, NODE, 10)
    text(770, clip_y, "0.5", 12, anchor="mm")
    wire(800, clip_y, stage_x0 + 12, clip_y, TYPES["float"][1])
    dot(stage_x0 + 12, clip_y, TYPES["float"][1])
    text(stage_x0, node_bottom - 44, "Keep the graph's precision Float: the vertex id", 10, MUTED)
    text(stage_x0, node_bottom - 30, "comes in through a UV channel (exact up to 2048 in half).", 10, MUTED)

    return image.resize((width, height), Image.LANCZOS)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args(argv)
    inputs, outputs = node_ports(SUB_GRAPH.read_text(encoding="utf-8"))
    draw_picture(inputs, outputs).save(args.out, optimize=True)
    print("wrote %s: %d inputs, %d outputs" % (args.out, len(inputs), len(outputs)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
