#!/usr/bin/env python3
"""Writes the package's Shader Graph files in Shader Graph 7.x's single-JSON ("legacy") format.

- ``Shaders/ShaderGraph/GPUAnimVertex.shadersubgraph``: a Sub Graph around the Custom Function
  ``GPUAnimShaderGraph`` (``Shaders/ShaderGraph/GPUAnimShaderGraph.hlsl``), its material
  properties on the blackboard and the package's three enum keywords.
- ``Samples~/Demo/ShaderGraph/GPUAnimLitGraph.shadergraph``: a URP Lit graph (PBR Master) that
  uses the Sub Graph for the vertex position, normal, tangent and alpha.

Their .meta files (and the sample folder's) are written too. The names come from the HLSL
function's parameter list and from ``Shaders/GPUAnimLitURP.shader``'s Properties block, so they
live in one place. The output is deterministic: node and property GUIDs are uuid5 of fixed names,
the text is formatted as Unity's JsonUtility pretty-prints it (4-space indents, floats as
float32 values written like 0.0 or 0.10000000149011612, no final newline).

Usage::

    python "Tools~/shadergraph/graphs.py"           # rewrite the files
    python "Tools~/shadergraph/graphs.py" --check   # exit 1 if a committed file differs
"""
import argparse
import json
import re
import struct
import sys
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

HLSL = "Shaders/ShaderGraph/GPUAnimShaderGraph.hlsl"
LIT_SHADER = "Shaders/GPUAnimLitURP.shader"
SUBGRAPH = "Shaders/ShaderGraph/GPUAnimVertex.shadersubgraph"
GRAPH = "Samples~/Demo/ShaderGraph/GPUAnimLitGraph.shadergraph"
SAMPLE_FOLDER = "Samples~/Demo/ShaderGraph"

FUNCTION = "GPUAnimShaderGraph"
SUBGRAPH_GUID = "0b10b42edfbb4c048fce2aff6ce10d61"
GRAPH_GUID = "2ce8c00d47cf4754a6273f023f9ce992"
SAMPLE_FOLDER_GUID = "c32fd7c3550a4d8cbe49a096fab17a84"
SUBGRAPH_PATH = "GPU Anim Baker"  # the Sub Graph's place in the Create Node menu
GRAPH_PATH = "GPUAnimBaker/Shader Graph"  # shader name: m_Path + "/" + file name
# The fileID of a Sub Graph asset's main object, as every legacy SubGraphNode writes it
# (ShaderSubGraphImporter adds the SubGraphAsset as "MainAsset").
SUBGRAPH_FILE_ID = -5475051401550479605
ALPHA_CLIP = 0.5  # the hand-written shaders' cut-off
# The PBR Master's slot for each Sub Graph output (PBRMasterNode.cs: Vertex Position, Vertex
# Normal, Vertex Tangent, Alpha).
MASTER_SLOT_OF_OUTPUT = {"Position": 9, "Normal": 10, "Tangent": 11, "Alpha": 7}

# Custom Function inputs that are not material properties: the mesh data they come from.
MESH_INPUTS = {"UV3": "uv", "BindNormal": "normal", "BindTangent": "tangent"}
SAMPLER_INPUT = "MapSampler"  # left unconnected: Shader Graph passes its default linear sampler

# The package's enum keywords (Shaders/GPUAnimKeywords.hlsl; MaterialSetup sets them):
# (reference, display name, KeywordDefinition (0 ShaderFeature, 1 MultiCompile), entries).
KEYWORDS = [
    ("_PLAY", "Play", 1, [("LOOP", "Loop"), ("ONCE", "Once"), ("PINGPONG", "Ping Pong")]),
    ("_DISPLAY", "Display", 1, [("NORMAL", "Normal"), ("TRAIL", "Trail"), ("TRAIL_SKIP", "Trail Skip"),
                                ("MOTION_BLUR", "Motion Blur"), ("TRAIL_DRIFT", "Trail Drift"),
                                ("TRAIL_SKIP_DRIFT", "Trail Skip Drift")]),
    ("_PRECISION", "Precision", 0, [("RGB24", "RGB24"), ("RGB24_AXIS", "RGB24 Axis"), ("RGB24X2", "RGB24x2"),
                                    ("HALF", "Half")]),
]
# The sample graph's colour inputs (MaterialBuilder's TargetTexture and TargetColor).
COLOR_TEXTURE, COLOR = "_MainTex", "_Color"

NAMESPACE = uuid.uuid5(uuid.NAMESPACE_DNS, "shadergraph.com.gpuanimbaker.baker")
NO_GROUP = "00000000-0000-0000-0000-000000000000"
TYPE = "UnityEditor.ShaderGraph."
EMPTY_TEXTURE = json.dumps({"texture": {"instanceID": 0}}, separators=(",", ":"))

# Enum values (Shader Graph 7.7.1): Precision, SlotType, ShaderStageCapability, CoordinateSpace,
# Texture2DShaderProperty.DefaultType.
INHERIT, FLOAT = 0, 1
INPUT, OUTPUT = 0, 1
VERTEX, FRAGMENT, ALL = 1, 2, 3
OBJECT, TANGENT = 0, 3
DEFAULT_TYPES = {"white": 0, "black": 1, "grey": 2, "gray": 2, "bump": 3}


def f32(value):
    """A float as the float32 Unity stores, as a Python float (so it prints like 0.0)."""
    return struct.unpack("<f", struct.pack("<f", float(value)))[0]


def guid(*names):
    """A fixed GUID (Unity's "d" format) for a named object."""
    return str(uuid.uuid5(NAMESPACE, "/".join(names)))


def guid_hash(text):
    """System.Guid.GetHashCode() of a GUID string (what SubGraphNode stores in m_PropertyIds)."""
    b = uuid.UUID(text).bytes_le
    a, short_b, short_c = struct.unpack("<ihh", b[:8])
    value = a ^ (((short_b << 16) & 0xFFFFFFFF) | (short_c & 0xFFFF)) ^ ((b[10] << 24) | b[15])
    value &= 0xFFFFFFFF
    return value - (1 << 32) if value >= 1 << 31 else value


def element(type_name, data):
    """A SerializationHelper.JSONSerializedElement: the type and its data as embedded JSON."""
    return {"typeInfo": {"fullName": type_name}, "JSONnodeData": json.dumps(data, indent=4)}


def vec(values, names="xyzw"):
    return {n: f32(v) for n, v in zip(names, values)}


# ---------------------------------------------------------------------------------------------
# Inputs: the HLSL function and the lit shader's Properties


def strip_comments(text):
    return re.sub(r"//[^\n]*", "", re.sub(r"/\*.*?\*/", "", text, flags=re.S))


def hlsl_overloads(text, name):
    """Every definition of `void name(...)`: a list of [(direction, type, parameter)]."""
    found = []
    for match in re.finditer(r"\bvoid\s+%s\s*\(([^)]*)\)" % re.escape(name), strip_comments(text)):
        params = []
        for part in match.group(1).split(","):
            words = part.split()
            if not words:
                continue
            direction = words[0] if words[0] in ("in", "out", "inout") else "in"
            words = words[1:] if words[0] in ("in", "out", "inout") else words
            params.append((direction, words[0], words[1]))
        found.append(params)
    return found


def function_parameters(root):
    """The parameters of the Texture2D + SamplerState GPUAnimShaderGraph_float (the one Shader
    Graph 7-9, and every node Shader Graph 10+ upgraded from a 7-9 file, calls)."""
    text = (root / HLSL).read_text(encoding="utf-8")
    for params in hlsl_overloads(text, FUNCTION + "_float"):
        if any(t == "SamplerState" for _, t, _ in params):
            return params
    raise SystemExit("%s: no %s_float taking a SamplerState" % (HLSL, FUNCTION))


PROPERTY_LINE = re.compile(r'^\s*((?:\[[^\]]*\]\s*)*)(_\w+)\s*\(\s*"([^"]*)"\s*,\s*(\w+)\s*\)\s*=\s*(.*?)\s*$', re.M)


def shader_properties(root, shader=LIT_SHADER):
    """{reference: (display name, ShaderLab type, default)} of a shader's Properties block."""
    text = (root / shader).read_text(encoding="utf-8")
    block = text[text.index("Properties"):text.index("SubShader")]
    found = {}
    for _, name, display, kind, default in PROPERTY_LINE.findall(block):
        if kind == "2D":
            value = re.match(r'"(\w*)"', default).group(1)
        elif kind in ("Vector", "Color"):
            value = tuple(float(v) for v in re.match(r"\(([^)]*)\)", default).group(1).split(","))
        else:
            value = float(default)
        found[name] = (display, kind, value)
    return found


# ---------------------------------------------------------------------------------------------
# Serialized objects (field order as Shader Graph 7.7.1 declares them)


def slot(kind, slot_id, name, slot_type, stage=ALL, output_name=None, **extra):
    """A MaterialSlot of type `kind` (short name) with its type's own fields."""
    data = {"m_Id": slot_id, "m_DisplayName": name, "m_SlotType": slot_type, "m_Priority": 2147483647,
            "m_Hidden": False, "m_ShaderOutputName": output_name or name, "m_StageCapability": stage}
    value = extra.get("value")
    if kind == "Vector1MaterialSlot":
        data.update(m_Value=f32(value or 0), m_DefaultValue=f32(extra.get("default", value or 0)), m_Labels=["X"])
    elif kind in ("Vector2MaterialSlot", "UVMaterialSlot"):
        data.update(m_Value=vec(value or (0, 0)), m_DefaultValue=vec((0, 0)), m_Labels=["X", "Y"])
        if kind == "UVMaterialSlot":
            data["m_Channel"] = extra.get("channel", 0)
    elif kind in ("Vector3MaterialSlot", "ColorRGBMaterialSlot", "PositionMaterialSlot", "NormalMaterialSlot",
                  "TangentMaterialSlot"):
        data.update(m_Value=vec(value or (0, 0, 0)), m_DefaultValue=vec((0, 0, 0)), m_Labels=["X", "Y", "Z"])
        if kind == "ColorRGBMaterialSlot":
            data["m_ColorMode"] = 0
        elif kind != "Vector3MaterialSlot":
            data["m_Space"] = extra["space"]
    elif kind == "Vector4MaterialSlot":
        data.update(m_Value=vec(value or (0, 0, 0, 0)), m_DefaultValue=vec((0, 0, 0, 0)))
    elif kind == "Texture2DInputMaterialSlot":
        data.update(m_Texture={"m_SerializedTexture": EMPTY_TEXTURE, "m_Guid": ""}, m_DefaultType=0)
    elif kind == "DynamicValueMaterialSlot":
        data.update(m_Value=matrix(value or 0.0), m_DefaultValue=matrix(identity=True))
    elif kind not in ("Texture2DMaterialSlot", "SamplerStateMaterialSlot"):
        raise ValueError(kind)
    return element(TYPE + kind, data)


def matrix(fill=0.0, identity=False):
    """A Matrix4x4 (e00 ... e33): every element `fill`, or the identity."""
    return {"e%d%d" % (r, c): f32(float(r == c) if identity else fill) for r in range(4) for c in range(4)}


def node(kind, node_guid, name, position, slots, base=True, **fields):
    """An AbstractMaterialNode; `base` False leaves out the fields older legacy nodes lack
    (m_NodeVersion, m_Precision, m_CustomColors), as Unity's own legacy files of that type do."""
    x, y, width, height = position
    data = {"m_GuidSerialized": node_guid, "m_GroupGuidSerialized": NO_GROUP, "m_Name": name}
    if base:
        data["m_NodeVersion"] = 0
    data["m_DrawState"] = {"m_Expanded": True, "m_Position": {
        "serializedVersion": "2", "x": f32(x), "y": f32(y), "width": f32(width), "height": f32(height)}}
    data["m_SerializableSlots"] = slots
    if base:
        data["m_Precision"] = fields.pop("precision", INHERIT)
    data["m_PreviewExpanded"] = fields.pop("preview", True)
    if base:
        data["m_CustomColors"] = {"m_SerializableColors": []}
    data.update(fields)
    return element(TYPE + kind, data)


def edge(out_guid, out_slot, in_guid, in_slot):
    return element("UnityEditor.Graphing.Edge", {
        "m_OutputSlot": {"m_SlotId": out_slot, "m_NodeGUIDSerialized": out_guid},
        "m_InputSlot": {"m_SlotId": in_slot, "m_NodeGUIDSerialized": in_guid}})


class Property:
    """A blackboard property: reference (m_OverrideReferenceName), display name, kind
    (Texture, Vector4, Vector1, Color) and default."""

    SHADERLAB = {"2D": "Texture", "Vector": "Vector4", "Float": "Vector1", "Color": "Color"}
    NODE_SLOT = {"Texture": "Texture2DMaterialSlot", "Vector4": "Vector4MaterialSlot",
                 "Vector1": "Vector1MaterialSlot", "Color": "Vector4MaterialSlot"}
    INPUT_SLOT = {"Texture": "Texture2DInputMaterialSlot", "Vector4": "Vector4MaterialSlot",
                  "Vector1": "Vector1MaterialSlot", "Color": "Vector4MaterialSlot"}

    def __init__(self, graph, reference, shader_entry):
        display, shaderlab, default = shader_entry
        self.reference, self.display, self.default = reference, display, default
        self.kind = self.SHADERLAB[shaderlab]
        self.guid = guid(graph, "property", reference)

    def serialized(self):
        head = {"m_Guid": {"m_GuidSerialized": self.guid}, "m_Name": self.display, "m_DefaultReferenceName": "",
                "m_OverrideReferenceName": self.reference, "m_GeneratePropertyBlock": True, "m_Precision": INHERIT}
        if self.kind == "Texture":
            head.update(m_Value={"m_SerializedTexture": EMPTY_TEXTURE, "m_Guid": ""}, m_Modifiable=True,
                        m_DefaultType=DEFAULT_TYPES[self.default])
            return element(TYPE + "TextureShaderProperty", head)
        head["m_Hidden"] = False
        if self.kind == "Vector1":
            head.update(m_Value=f32(self.default), m_FloatType=0, m_RangeValues=vec((0, 1)))
            return element(TYPE + "Vector1ShaderProperty", head)
        if self.kind == "Vector4":
            head["m_Value"] = vec(self.default)
            return element(TYPE + "Vector4ShaderProperty", head)
        head.update(m_Value=vec(self.default, "rgba"), m_ColorMode=0)
        return element(TYPE + "ColorShaderProperty", head)

    def node(self, graph, position):
        """A PropertyNode for it (its one output slot, id 0, is named after the property)."""
        out = slot(self.NODE_SLOT[self.kind], 0, self.display, OUTPUT, output_name="Out")
        return node("PropertyNode", self.node_guid(graph), "Property", position, [out],
                    m_PropertyGuidSerialized=self.guid)

    def node_guid(self, graph):
        return guid(graph, "node", "property", self.reference)


def keyword(graph, reference, display, definition, entries):
    return element(TYPE + "ShaderKeyword", {
        "m_Guid": {"m_GuidSerialized": guid(graph, "keyword", reference)}, "m_Name": display,
        "m_DefaultReferenceName": "", "m_OverrideReferenceName": reference,
        # Not exposed: the bake and GPUAnimMaterials set the keywords on the material.
        "m_GeneratePropertyBlock": False,
        "m_KeywordType": 1,  # Enum
        "m_KeywordDefinition": definition,
        "m_KeywordScope": 0,  # Local
        "m_Entries": [{"id": i + 1, "displayName": d, "referenceName": r} for i, (r, d) in enumerate(entries)],
        "m_Value": 0,
        # Neither editable nor exposable, as Shader Graph's own built-in keywords: Shader Graph
        # 12+ exposes every exposable enum keyword of a 7.x file on upgrade (ShaderKeyword
        # OnAfterDeserialize, sgVersion 0), which would give the material a KeywordEnum
        # property that resets the keywords the bake set.
        "m_IsEditable": False,
        "m_IsExposable": False,
    })


def document(properties, keywords, nodes, edges, path, output_guid):
    """The GraphData fields in Shader Graph 7.7.1's order."""
    return json.dumps({
        "m_SerializedProperties": properties,
        "m_SerializedKeywords": keywords,
        "m_SerializableNodes": nodes,
        "m_Groups": [],
        "m_StickyNotes": [],
        "m_SerializableEdges": edges,
        "m_PreviewData": {"serializedMesh": {"m_SerializedMesh": json.dumps({"mesh": {"instanceID": 0}},
                                                                            separators=(",", ":")), "m_Guid": ""}},
        "m_Path": path,
        "m_ConcretePrecision": 0,  # Float
        "m_ActiveOutputNodeGuidSerialized": output_guid,
    }, indent=4)


# ---------------------------------------------------------------------------------------------
# The Sub Graph


SLOT_OF_HLSL = {"float": "Vector1MaterialSlot", "float2": "Vector2MaterialSlot", "float3": "Vector3MaterialSlot",
                "float4": "Vector4MaterialSlot", "Texture2D": "Texture2DInputMaterialSlot",
                "SamplerState": "SamplerStateMaterialSlot"}


def width_of(text):
    """A node width that fits its title (Unity re-measures nodes when it draws them)."""
    return float(max(120, 7 * len(text) + 56))


def subgraph_properties(root):
    """The Sub Graph's properties: one per Custom Function input that is a material property."""
    props = shader_properties(root)
    found = []
    for direction, _, name in function_parameters(root):
        if direction == "in" and name not in MESH_INPUTS and name != SAMPLER_INPUT:
            found.append(Property("GPUAnimVertex", "_" + name, props["_" + name]))
    return found


def subgraph_outputs(root):
    """[(Sub Graph output slot id, name, slot type, Custom Function slot id)]: the function's
    outputs, numbered from 1 as SubGraphOutputNode.AddSlot numbers them."""
    outs = [(slot_id, name, SLOT_OF_HLSL[t]) for slot_id, (d, t, name) in enumerate(function_parameters(root))
            if d == "out"]
    return [(index + 1, name, kind, function_slot) for index, (function_slot, name, kind) in enumerate(outs)]


def subgraph(root):
    params = function_parameters(root)
    props = {p.reference: p for p in subgraph_properties(root)}
    g = "GPUAnimVertex"
    function_guid = guid(g, "node", "custom function")
    output_guid = guid(g, "node", "output")
    uv_guid, normal_guid, tangent_guid = (guid(g, "node", n) for n in ("uv2", "normal", "tangent"))

    function_slots, edges, nodes = [], [], []
    inputs = [p for p in params if p[0] == "in"]
    y_property = -300.0
    for slot_id, (direction, hlsl_type, name) in enumerate(params):
        function_slots.append(slot(SLOT_OF_HLSL[hlsl_type], slot_id, name, INPUT if direction == "in" else OUTPUT))
    # Input nodes, in the function's input order, right-aligned against the function.
    right = -480.0
    for slot_id, (direction, hlsl_type, name) in enumerate(inputs):
        p = props.get("_" + name)
        if p is not None:
            w = width_of(p.display)
            nodes.append(p.node(g, (right - w, y_property, w, 34.0)))
            edges.append(edge(p.node_guid(g), 0, function_guid, slot_id))
            y_property += 44.0
        elif MESH_INPUTS.get(name) == "uv":
            edges.append(edge(uv_guid, 0, function_guid, slot_id))
        elif MESH_INPUTS.get(name) == "normal":
            edges.append(edge(normal_guid, 0, function_guid, slot_id))
        elif MESH_INPUTS.get(name) == "tangent":
            edges.append(edge(tangent_guid, 0, function_guid, slot_id))
    nodes.insert(0, node("UVNode", uv_guid, "UV", (right - 145.0, -460.0, 145.0, 128.0),
                         [slot("Vector4MaterialSlot", 0, "Out", OUTPUT)], precision=FLOAT, preview=False,
                         m_OutputChannel=2))  # UV2: the mesh's uv3 (TEXCOORD2)
    nodes.append(node("NormalVectorNode", normal_guid, "Normal Vector", (right - 206.0, y_property + 16.0, 206.0, 130.0),
                      [slot("Vector3MaterialSlot", 0, "Out", OUTPUT)], preview=False, m_Space=OBJECT))
    nodes.append(node("TangentVectorNode", tangent_guid, "Tangent Vector",
                      (right - 206.0, y_property + 166.0, 206.0, 130.0),
                      [slot("Vector3MaterialSlot", 0, "Out", OUTPUT)], preview=False, m_Space=OBJECT))
    nodes.insert(0, node("CustomFunctionNode", function_guid, "Custom Function",
                         (-420.0, -460.0, 280.0, 22.0 * len(params) + 60.0), function_slots, precision=FLOAT,
                         preview=False, m_SourceType=0, m_FunctionName=FUNCTION,
                         m_FunctionSource=meta_guid(root, HLSL), m_FunctionBody="Enter function body here..."))
    output_slots = []
    for slot_id, name, kind, function_slot in subgraph_outputs(root):
        output_slots.append(slot(kind, slot_id, name, INPUT))
        edges.append(edge(function_guid, function_slot, output_guid, slot_id))
    nodes.insert(0, node("SubGraphOutputNode", output_guid, "Output", (-60.0, -460.0, 160.0, 149.0), output_slots))
    keywords = [keyword(g, *k) for k in KEYWORDS]
    return document([p.serialized() for p in props.values()], keywords, nodes, edges, SUBGRAPH_PATH, "")


# ---------------------------------------------------------------------------------------------
# The sample graph


def linear_to_gamma(value):
    """Mathf.LinearToGammaSpace (the PBR Master's default Albedo is Color.grey.gamma)."""
    return 1.055 * value ** (1.0 / 2.4) - 0.055 if value > 0.0031308 else 12.92 * value


def pbr_master(master_guid, position):
    """A PBRMasterNode with Shader Graph 7.7.1's slots (PBRMasterNode.cs), alpha clip on."""
    grey = linear_to_gamma(0.5)
    slots = [
        slot("PositionMaterialSlot", 9, "Vertex Position", INPUT, VERTEX, space=OBJECT),
        slot("NormalMaterialSlot", 10, "Vertex Normal", INPUT, VERTEX, space=OBJECT),
        slot("TangentMaterialSlot", 11, "Vertex Tangent", INPUT, VERTEX, space=OBJECT),
        slot("ColorRGBMaterialSlot", 0, "Albedo", INPUT, FRAGMENT, value=(grey, grey, grey)),
        slot("NormalMaterialSlot", 1, "Normal", INPUT, FRAGMENT, space=TANGENT),
        slot("ColorRGBMaterialSlot", 4, "Emission", INPUT, FRAGMENT),
        slot("Vector1MaterialSlot", 2, "Metallic", INPUT, FRAGMENT, value=0.0),
        slot("Vector1MaterialSlot", 5, "Smoothness", INPUT, FRAGMENT, value=0.5),
        slot("Vector1MaterialSlot", 6, "Occlusion", INPUT, FRAGMENT, value=1.0),
        slot("Vector1MaterialSlot", 7, "Alpha", INPUT, FRAGMENT, value=1.0),
        # A threshold above 0 turns alpha clipping on (URP 7's UniversalPBRSubShader, and the
        # Shader Graph 10+ upgrade: UniversalTarget.TryUpgradeFromMasterNode).
        slot("Vector1MaterialSlot", 8, "AlphaClipThreshold", INPUT, FRAGMENT, value=ALPHA_CLIP, default=0.0),
    ]
    return node("PBRMasterNode", master_guid, "PBR Master", position, slots, m_SerializableSubShaders=[
        element("UnityEditor.Rendering.Universal.UniversalPBRSubShader", {})],
        m_Model=1, m_SurfaceType=0, m_AlphaMode=0, m_TwoSided=False)


def graph(root):
    g = "GPUAnimLitGraph"
    sub_props = subgraph_properties(root)
    props_of_shader = shader_properties(root)
    props = [Property(g, p.reference, props_of_shader[p.reference]) for p in sub_props]
    color_texture = Property(g, COLOR_TEXTURE, props_of_shader[COLOR_TEXTURE])
    color = Property(g, COLOR, props_of_shader[COLOR])
    master_guid, sub_guid = guid(g, "node", "pbr master"), guid(g, "node", "GPUAnimVertex")
    sample_guid, multiply_guid = guid(g, "node", "sample color texture"), guid(g, "node", "multiply color")

    nodes, edges = [], []
    sub_slots = []
    y = -300.0
    for sub_prop, p in zip(sub_props, props):
        slot_id = guid_hash(sub_prop.guid)
        value = sub_prop.default if p.kind in ("Vector4", "Vector1") else None
        sub_slots.append(slot(Property.INPUT_SLOT[p.kind], slot_id, sub_prop.display, INPUT,
                              output_name=sub_prop.reference, value=value,
                              default=0.0 if p.kind == "Vector1" else None))
        w = width_of(p.display)
        nodes.append(p.node(g, (-120.0 - w, y, w, 34.0)))
        edges.append(edge(p.node_guid(g), 0, sub_guid, slot_id))
        y += 44.0
    for slot_id, name, kind, _ in subgraph_outputs(root):
        sub_slots.append(slot(kind, slot_id, name, OUTPUT))
        edges.append(edge(sub_guid, slot_id, master_guid, MASTER_SLOT_OF_OUTPUT[name]))
    reference = json.dumps({"subGraph": {"fileID": SUBGRAPH_FILE_ID, "guid": SUBGRAPH_GUID, "type": 3}}, indent=4)
    nodes.insert(0, node("SubGraphNode", sub_guid, "GPUAnimVertex", (-60.0, -300.0, 300.0, 22.0 * len(sub_slots) + 60.0),
                         sub_slots, base=False, preview=False, m_SerializedSubGraph=reference,
                         m_PropertyGuids=[p.guid for p in sub_props],
                         m_PropertyIds=[guid_hash(p.guid) for p in sub_props]))
    nodes.insert(0, pbr_master(master_guid, (420.0, -300.0, 200.0, 412.0)))

    # Albedo: the colour texture at UV0 times the colour.
    y_color = y + 60.0
    w = width_of(color_texture.display)
    nodes.append(color_texture.node(g, (-300.0 - w, y_color, w, 34.0)))
    nodes.append(node("SampleTexture2DNode", sample_guid, "Sample Texture 2D", (-260.0, y_color, 183.0, 251.0), [
        slot("Vector4MaterialSlot", 0, "RGBA", OUTPUT, FRAGMENT),
        slot("Vector1MaterialSlot", 4, "R", OUTPUT, FRAGMENT),
        slot("Vector1MaterialSlot", 5, "G", OUTPUT, FRAGMENT),
        slot("Vector1MaterialSlot", 6, "B", OUTPUT, FRAGMENT),
        slot("Vector1MaterialSlot", 7, "A", OUTPUT, FRAGMENT),
        slot("Texture2DInputMaterialSlot", 1, "Texture", INPUT),
        slot("UVMaterialSlot", 2, "UV", INPUT, channel=0),
        slot("SamplerStateMaterialSlot", 3, "Sampler", INPUT),
    ], preview=False, m_TextureType=0, m_NormalMapSpace=0))
    nodes.append(color.node(g, (-260.0, y_color + 270.0, 120.0, 34.0)))
    nodes.append(node("MultiplyNode", multiply_guid, "Multiply", (40.0, y_color, 130.0, 118.0), [
        slot("DynamicValueMaterialSlot", 0, "A", INPUT, value=0.0),
        slot("DynamicValueMaterialSlot", 1, "B", INPUT, value=2.0),
        slot("DynamicValueMaterialSlot", 2, "Out", OUTPUT, value=0.0),
    ], base=False, preview=False))
    edges += [edge(color_texture.node_guid(g), 0, sample_guid, 1), edge(sample_guid, 0, multiply_guid, 0),
              edge(color.node_guid(g), 0, multiply_guid, 1), edge(multiply_guid, 2, master_guid, 0)]
    properties = [p.serialized() for p in props + [color_texture, color]]
    return document(properties, [], nodes, edges, GRAPH_PATH, master_guid)


# ---------------------------------------------------------------------------------------------
# Files


def meta_guid(root, path):
    match = re.search(r"^guid: ([0-9a-f]{32})$", (root / (path + ".meta")).read_text(encoding="utf-8"), re.M)
    if not match:
        raise SystemExit("%s.meta has no guid" % path)
    return match.group(1)


FOLDER_META = ("fileFormatVersion: 2\nguid: %s\nfolderAsset: yes\nDefaultImporter:\n  externalObjects: {}\n"
               "  userData: \n  assetBundleName: \n  assetBundleVariant: \n")


def outputs(root=ROOT):
    """{path relative to root: text} of every file the generator owns."""
    root = Path(root)
    return {
        SUBGRAPH: subgraph(root),
        SUBGRAPH + ".meta": "fileFormatVersion: 2\nguid: %s\n" % SUBGRAPH_GUID,
        SAMPLE_FOLDER + ".meta": FOLDER_META % SAMPLE_FOLDER_GUID,
        GRAPH: graph(root),
        GRAPH + ".meta": "fileFormatVersion: 2\nguid: %s\n" % GRAPH_GUID,
    }


def differences(root=ROOT):
    """The owned files whose committed text differs from the generator's."""
    root = Path(root)
    found = []
    for path, text in outputs(root).items():
        target = root / path
        if not target.is_file() or target.read_bytes() != text.encode("utf-8"):
            found.append(path)
    return found


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if a committed file differs")
    parser.add_argument("--root", default=str(ROOT), help="the package root (default: this repository)")
    args = parser.parse_args(argv)
    root = Path(args.root)
    if args.check:
        stale = differences(root)
        for path in stale:
            print("%s differs from the generator's output; run python \"Tools~/shadergraph/graphs.py\"" % path,
                  file=sys.stderr)
        return 1 if stale else 0
    for path, text in outputs(root).items():
        target = root / path
        target.parent.mkdir(parents=True, exist_ok=True)
        if not target.is_file() or target.read_bytes() != text.encode("utf-8"):
            target.write_bytes(text.encode("utf-8"))
            print("wrote", path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
