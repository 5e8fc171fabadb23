"""Checks for the package's Shader Graph files (Shader Graph 7.x's single-JSON, "legacy", format).

A legacy graph is one JSON object: GraphData's fields, where every property, keyword, node, slot,
sub shader and edge is a SerializationHelper.JSONSerializedElement, {"typeInfo": {"fullName":
type}, "JSONnodeData": "<that object's own JSON, as a string>"}. parse_graph() decodes one into
a Graph; the *_problems() functions return one message per mistake (an empty list: none), each
naming the file and what broke, so a test can show that a broken copy is caught.

The reference for the format is Unity's own legacy files under ../shared/unity-srp (URP's
Autodesk Interactive graphs, Shader Graph's SpeedTree8Wind and example sub graphs, in every
version there): UnityLegacy collects their type names and the key paths of each type's data.
Nothing is copied from them; they are read and compared against.
"""
import json
import os
import re
import struct
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Iterable, List, Optional, Set, Tuple

REPO_ROOT = Path(__file__).resolve().parents[3]  # tests -> python -> Tools~ -> repo
SHARED = REPO_ROOT.parent / "shared"
UNITY_SRP = SHARED / "unity-srp"
# Shader Graph's C# sources by version tag (a git directory of the needle-mirror copy), optional.
SG_SOURCES = Path(os.environ.get("GPUANIM_SHADERGRAPH_SOURCES")
                  or REPO_ROOT.parent / ".mirror" / "needle-mirror+com.unity.shadergraph" / "repo")

SUBGRAPH = Path("Shaders/ShaderGraph/GPUAnimVertex.shadersubgraph")
GRAPH = Path("Samples~/Demo/ShaderGraph/GPUAnimLitGraph.shadergraph")
HLSL = Path("Shaders/ShaderGraph/GPUAnimShaderGraph.hlsl")
LIT_SHADER = Path("Shaders/GPUAnimLitURP.shader")
UNLIT_SHADER = Path("Shaders/GPUAnimUnlitURP.shader")
PROPERTY_NAMES = Path("Runtime/Core/ShaderPropertyNames.cs")
MATERIAL_BUILDER = Path("Editor/MaterialBuilder.cs")

T = "UnityEditor.ShaderGraph."

# Types the package's files use that none of Unity's legacy files contain, each with the Shader
# Graph 7.7.1 source file that defines it (and its FormerName, where the name is a former one)
# and a type of Unity's legacy files whose serialized fields it shares (the same base class and
# no [SerializeField] of its own beyond that type's), or None where a check of its own covers it.
ABSENT_FROM_UNITY = {
    T + "ShaderKeyword": ("Editor/Data/Graphs/ShaderKeyword.cs", None),  # keyword_field_problems
    # VectorShaderProperty subclasses without fields of their own; FormerName on the class.
    T + "Vector4ShaderProperty": ("Editor/Data/Graphs/Vector4ShaderProperty.cs", T + "Vector2ShaderProperty"),
    # GeometryNode subclasses (m_Space) without fields of their own.
    T + "TangentVectorNode": ("Editor/Data/Nodes/Input/Geometry/TangentVectorNode.cs", T + "NormalVectorNode"),
    # SpaceMaterialSlot subclasses (the PBR Master's Vertex Tangent; Unity's graphs predate it).
    T + "TangentMaterialSlot": ("Editor/Data/Graphs/TangentMaterialSlot.cs", T + "NormalMaterialSlot"),
}
# Top-level keys beyond those of Unity's legacy files of a kind: Unity's legacy .shadergraph
# files predate keywords, but GraphData (7.7.1, Editor/Data/Graphs/GraphData.cs:43) serializes
# m_SerializedKeywords for graphs and sub graphs alike, as Unity's own legacy sub graph
# SpeedTree8Wind shows, and Shader Graph 10+ reads it back (Legacy/GraphData0.cs).
EXTRA_TOP_LEVEL = {"graph": {"m_SerializedKeywords"}, "subgraph": set()}
# A ShaderKeyword field of Shader Graph 7.x that multi-JSON keywords lack: 7.7.1's
# ShaderKeyword.cs:112 (m_IsExposable; Shader Graph 10 replaced it by !isBuiltIn).
KEYWORD_7_ONLY = {"m_IsExposable"}
JSON_OBJECT_FIELDS = {"m_SGVersion", "m_Type", "m_ObjectId"}  # multi-JSON's JsonObject, not ShaderInput

# Nodes whose slots the node's class fixes (not the user): our slots of these types must be the
# ones (id, type, direction) of Unity's legacy nodes of that type. The PBR Master also has the
# Vertex Normal (10) and Vertex Tangent (11) slots of PBRMasterNode.cs (7.7.1, lines 143-144),
# which Unity's Autodesk graphs predate; URP's Shader Graph 10+ upgrade maps 9, 10, 11 to the
# vertex blocks (UniversalLitSubTarget.TryUpgradeFromMasterNode).
FIXED_SLOT_NODES = {T + "SampleTexture2DNode", T + "UVNode", T + "NormalVectorNode", T + "MultiplyNode",
                    T + "PBRMasterNode"}
EXTRA_FIXED_SLOTS = {T + "PBRMasterNode": {(10, T + "NormalMaterialSlot", 0), (11, T + "TangentMaterialSlot", 0)}}

# Slot types by what they carry, for edge compatibility (Shader Graph connects vectors of any
# size to one another, a texture only to a texture, a sampler only to a sampler).
TEXTURE_SLOTS = {T + "Texture2DMaterialSlot", T + "Texture2DInputMaterialSlot"}
SAMPLER_SLOTS = {T + "SamplerStateMaterialSlot"}
# PropertyNode's output slot for each property type (PropertyNode.cs 7.7.1, AddOutputSlot).
PROPERTY_NODE_SLOT = {T + "TextureShaderProperty": T + "Texture2DMaterialSlot",
                      T + "Vector1ShaderProperty": T + "Vector1MaterialSlot",
                      T + "Vector2ShaderProperty": T + "Vector2MaterialSlot",
                      T + "Vector4ShaderProperty": T + "Vector4MaterialSlot",
                      T + "ColorShaderProperty": T + "Vector4MaterialSlot",
                      T + "BooleanShaderProperty": T + "BooleanMaterialSlot"}
# SubGraphNode's input slot for each property type (MaterialSlot.CreateMaterialSlot for an input).
SUBGRAPH_INPUT_SLOT = dict(PROPERTY_NODE_SLOT, **{T + "TextureShaderProperty": T + "Texture2DInputMaterialSlot"})
# The ShaderLab property type of each property type.
SHADERLAB_TYPE = {T + "TextureShaderProperty": "2D", T + "Vector4ShaderProperty": "Vector",
                  T + "Vector1ShaderProperty": "Float", T + "ColorShaderProperty": "Color"}
TEXTURE_DEFAULTS = ["white", "black", "grey", "bump"]  # Texture2DShaderProperty.DefaultType
# HLSL parameter type of each Custom Function slot type, at a precision.
HLSL_OF_SLOT = {T + "Vector1MaterialSlot": "{p}", T + "Vector2MaterialSlot": "{p}2", T + "Vector3MaterialSlot": "{p}3",
                T + "Vector4MaterialSlot": "{p}4", T + "Texture2DInputMaterialSlot": "Texture2D",
                T + "SamplerStateMaterialSlot": "SamplerState"}
INPUT, OUTPUT = 0, 1  # SlotType


class GraphError(ValueError):
    pass


@dataclass
class Slot:
    type: str
    data: dict

    @property
    def id(self) -> int:
        return self.data.get("m_Id")

    @property
    def name(self) -> str:
        return self.data.get("m_DisplayName")

    @property
    def is_output(self) -> bool:
        return self.data.get("m_SlotType") == OUTPUT


@dataclass
class Node:
    type: str
    data: dict
    slots: List[Slot]

    @property
    def guid(self) -> str:
        return self.data.get("m_GuidSerialized")

    @property
    def label(self) -> str:
        return "%s %r (%s)" % (short(self.type), self.data.get("m_Name"), self.guid)

    def slot(self, slot_id) -> Optional[Slot]:
        return next((s for s in self.slots if s.id == slot_id), None)

    def slot_named(self, name) -> Optional[Slot]:
        return next((s for s in self.slots if s.name == name), None)


@dataclass
class Edge:
    out_node: str
    out_slot: int
    in_node: str
    in_slot: int


@dataclass
class Graph:
    name: str
    kind: str  # "graph" (.shadergraph) or "subgraph" (.shadersubgraph)
    top: dict  # the top-level object, JSONnodeData left as strings
    properties: List[Tuple[str, dict]] = field(default_factory=list)
    keywords: List[Tuple[str, dict]] = field(default_factory=list)
    nodes: List[Node] = field(default_factory=list)
    edges: List[Edge] = field(default_factory=list)
    elements: List[Tuple[str, str, dict]] = field(default_factory=list)  # (where, type, data) of every element

    def node(self, node_guid) -> Optional[Node]:
        return next((n for n in self.nodes if n.guid == node_guid), None)

    def nodes_of(self, type_name) -> List[Node]:
        return [n for n in self.nodes if n.type == type_name]

    def property_by_reference(self, reference) -> Optional[Tuple[str, dict]]:
        return next((p for p in self.properties if p[1].get("m_OverrideReferenceName") == reference), None)

    def edges_into(self, node_guid, slot_id) -> List[Edge]:
        return [e for e in self.edges if e.in_node == node_guid and e.in_slot == slot_id]


def short(type_name: str) -> str:
    return type_name.rsplit(".", 1)[-1]


def _element(value, where) -> Tuple[str, dict]:
    if not (isinstance(value, dict) and isinstance(value.get("typeInfo"), dict)
            and isinstance(value["typeInfo"].get("fullName"), str) and isinstance(value.get("JSONnodeData"), str)):
        raise GraphError("%s: not a JSONSerializedElement ({typeInfo: {fullName}, JSONnodeData: string})" % where)
    try:
        data = json.loads(value["JSONnodeData"]) if value["JSONnodeData"] else {}
    except ValueError as e:
        raise GraphError("%s: JSONnodeData of %s is not JSON (%s)" % (where, value["typeInfo"]["fullName"], e))
    return value["typeInfo"]["fullName"], data


def parse_graph(text: str, name: str) -> Graph:
    """A legacy graph or sub graph (the kind from the file name's extension)."""
    try:
        top = json.loads(text)
    except ValueError as e:
        raise GraphError("%s: not one JSON object (%s); a multi-JSON (Shader Graph 10+) file?" % (name, e))
    if not isinstance(top, dict) or "m_SerializableNodes" not in top:
        raise GraphError("%s: no m_SerializableNodes: not the single-JSON (legacy) format" % name)
    kind = "subgraph" if name.endswith(".shadersubgraph") else "graph"
    graph = Graph(name, kind, top)

    def elements(key):
        value = top.get(key, [])
        if not isinstance(value, list):
            raise GraphError("%s: %s is not a list" % (name, key))
        return [_element(v, "%s %s[%d]" % (name, key, i)) for i, v in enumerate(value)]

    graph.properties = elements("m_SerializedProperties")
    graph.keywords = elements("m_SerializedKeywords")
    graph.elements += [("property", t, d) for t, d in graph.properties] + [("keyword", t, d) for t, d in graph.keywords]
    for type_name, data in elements("m_SerializableNodes"):
        slots = [Slot(*_element(s, "%s node %s slot" % (name, data.get("m_GuidSerialized"))))
                 for s in data.get("m_SerializableSlots", [])]
        graph.nodes.append(Node(type_name, data, slots))
        graph.elements.append(("node", type_name, data))
        graph.elements += [("slot of %s" % short(type_name), s.type, s.data) for s in slots]
        for i, sub in enumerate(data.get("m_SerializableSubShaders", [])):
            graph.elements.append(("sub shader", *_element(sub, "%s node %s sub shader" % (name, data.get("m_Name")))))
    for type_name, data in elements("m_SerializableEdges"):
        graph.elements.append(("edge", type_name, data))
        try:
            graph.edges.append(Edge(data["m_OutputSlot"]["m_NodeGUIDSerialized"], data["m_OutputSlot"]["m_SlotId"],
                                    data["m_InputSlot"]["m_NodeGUIDSerialized"], data["m_InputSlot"]["m_SlotId"]))
        except (KeyError, TypeError):
            raise GraphError("%s: an edge without m_OutputSlot/m_InputSlot {m_SlotId, m_NodeGUIDSerialized}" % name)
    return graph


def load_graph(path: Path) -> Graph:
    return parse_graph(Path(path).read_text(encoding="utf-8"), Path(path).name)


def multi_json_objects(text: str) -> List[dict]:
    """The objects of a multi-JSON (Shader Graph 10+) file: JSON objects one after another."""
    decoder, i, found = json.JSONDecoder(), 0, []
    while True:
        while i < len(text) and text[i].isspace():
            i += 1
        if i >= len(text):
            return found
        obj, i = decoder.raw_decode(text, i)
        found.append(obj)


def key_paths(obj, prefix="") -> Set[str]:
    """Every key path of an element's data ("m_DrawState.m_Position.x", "m_Entries[].id"), not
    descending into nested JSONSerializedElements (slots, sub shaders), which are elements of their own."""
    found = set()
    if isinstance(obj, dict):
        for key, value in obj.items():
            path = prefix + key
            found.add(path)
            if isinstance(value, dict):
                found |= key_paths(value, path + ".")
            elif isinstance(value, list):
                for item in value:
                    if isinstance(item, dict) and "typeInfo" not in item:
                        found |= key_paths(item, path + "[].")
    return found


def guid_hash(text: str) -> int:
    """System.Guid.GetHashCode() (.NET reference source): _a ^ ((_b << 16) | (ushort)_c) ^ ((_f << 24) | _k),
    the slot id SubGraphNode gives a property (m_PropertyIds; SubGraphNode.cs 7.7.1, UpdateSlots)."""
    b = uuid.UUID(text).bytes_le
    a, short_b, short_c = struct.unpack("<ihh", b[:8])
    value = (a ^ (((short_b << 16) & 0xFFFFFFFF) | (short_c & 0xFFFF)) ^ ((b[10] << 24) | b[15])) & 0xFFFFFFFF
    return value - (1 << 32) if value >= 1 << 31 else value


# ---------------------------------------------------------------------------------------------
# Unity's own files


class UnityLegacy:
    """Unity's own legacy graphs and sub graphs (every version under unity-srp), and the
    ShaderKeyword objects of its multi-JSON SpeedTree8_PBRLit graphs."""

    def __init__(self, root: Path = UNITY_SRP):
        self.root = Path(root)
        self.graphs: List[Tuple[str, Graph]] = []  # (version/file, graph)
        self.multi_json_keywords: List[Tuple[str, dict]] = []
        for path in sorted(p for p in self.root.rglob("*") if p.is_file() and p.suffix in (".shadergraph", ".shadersubgraph")):
            label = "%s/%s" % (path.relative_to(self.root).parts[0], path.name)
            text = path.read_text(encoding="utf-8-sig")
            try:
                self.graphs.append((label, parse_graph(text, path.name)))
            except GraphError:
                if path.name.startswith("SpeedTree8_PBRLit"):
                    self.multi_json_keywords += [(label, o) for o in multi_json_objects(text)
                                                 if o.get("m_Type") == T + "ShaderKeyword"]
        self.paths: Dict[str, List[Set[str]]] = {}
        self.slots: Dict[str, List[Set[Tuple[int, str, int]]]] = {}
        for _, graph in self.graphs:
            for _, type_name, data in graph.elements:
                self.paths.setdefault(type_name, []).append(key_paths(data))
            for node in graph.nodes:
                self.slots.setdefault(node.type, []).append({(s.id, s.type, s.data.get("m_SlotType")) for s in node.slots})

    @property
    def found(self) -> bool:
        return bool(self.graphs)

    def top_keys(self, kind: str) -> List[Set[str]]:
        return [set(g.top) for _, g in self.graphs if g.kind == kind]

    def subgraph_file_ids(self) -> Set[int]:
        ids = set()
        for _, graph in self.graphs:
            for node in graph.nodes_of(T + "SubGraphNode"):
                ids.add(json.loads(node.data["m_SerializedSubGraph"])["subGraph"]["fileID"])
        return ids


def _bounds(sets: List[Set]) -> Tuple[Set, Set]:
    return set.intersection(*sets), set.union(*sets)


def _compare(ours: Set[str], sets: List[Set[str]], what: str, against: str) -> List[str]:
    inter, union = _bounds(sets)
    found = []
    if inter - ours:
        found.append("%s lacks %s, which every %s of Unity's legacy files has" % (what, sorted(inter - ours), against))
    if ours - union:
        found.append("%s has %s, which no %s of Unity's legacy files has" % (what, sorted(ours - union), against))
    return found


def structure_problems(graph: Graph, unity: UnityLegacy) -> List[str]:
    """Top-level keys, type names and each element's key paths against Unity's legacy files."""
    found = []
    kind_sets = unity.top_keys(graph.kind)
    all_sets = [s for k in ("graph", "subgraph") for s in unity.top_keys(k)]
    extra = EXTRA_TOP_LEVEL[graph.kind]
    ours = set(graph.top)
    inter, union = _bounds(kind_sets)
    if inter - ours:
        found.append("%s: top-level keys %s missing (every legacy %s of Unity's has them)"
                     % (graph.name, sorted(inter - ours), graph.kind))
    if ours - union - extra:
        found.append("%s: top-level keys %s are in none of Unity's legacy %s files"
                     % (graph.name, sorted(ours - union - extra), graph.kind))
    if (union | extra) - ours:
        found.append("%s: top-level keys %s missing (Unity's legacy %s files have them)"
                     % (graph.name, sorted((union | extra) - ours), graph.kind))
    if ours - set.union(*all_sets):
        found.append("%s: top-level keys %s are in no legacy file of Unity's" % (graph.name, sorted(ours - set.union(*all_sets))))
    for where, type_name, data in graph.elements:
        what = "%s: %s %s%s" % (graph.name, where, short(type_name),
                                " %r" % (data.get("m_Name") or data.get("m_DisplayName"))
                                if data.get("m_Name") or data.get("m_DisplayName") else "")
        if type_name in unity.paths:
            found += _compare(key_paths(data), unity.paths[type_name], what, short(type_name))
        elif type_name in ABSENT_FROM_UNITY:
            sibling = ABSENT_FROM_UNITY[type_name][1]
            if sibling is not None:
                if sibling not in unity.paths:
                    found.append("%s: %s's stand-in %s is not in Unity's legacy files either" % (what, short(type_name), sibling))
                else:
                    found += _compare(key_paths(data), unity.paths[sibling], what, short(sibling))
        else:
            found.append("%s: type %s is in none of Unity's legacy files (nor in ABSENT_FROM_UNITY)" % (what, type_name))
    return found


def keyword_field_problems(graph: Graph, unity: UnityLegacy) -> List[str]:
    """Each ShaderKeyword's fields against the ShaderKeyword objects of Unity's multi-JSON graphs
    (less multi-JSON's own JsonObject fields) and the legacy ShaderInput fields."""
    found = []
    multi = [set(k) - JSON_OBJECT_FIELDS for _, k in unity.multi_json_keywords]
    if not multi:
        return ["no ShaderKeyword in Unity's multi-JSON graphs to compare %s's keywords with" % graph.name]
    keyword_inter, keyword_union = _bounds(multi)
    # The ShaderInput fields as legacy files write them: fields every legacy property has that
    # keywords have too (m_Guid, m_Name, m_DefaultReferenceName, m_OverrideReferenceName,
    # m_GeneratePropertyBlock; m_Value is AbstractShaderProperty<T>'s and ShaderKeyword's).
    legacy_props = [p for t, sets in unity.paths.items() if t.endswith("ShaderProperty") for p in sets]
    legacy_input = {k for k in set.intersection(*legacy_props) if "." not in k} & keyword_union
    entry_keys = _bounds([{e for e in k.keys()} for _, kw in unity.multi_json_keywords for k in kw.get("m_Entries", [])])
    for type_name, data in graph.keywords:
        what = "%s: keyword %r" % (graph.name, data.get("m_Name"))
        ours = set(data)
        if legacy_input - ours:
            found.append("%s lacks the ShaderInput fields %s" % (what, sorted(legacy_input - ours)))
        if keyword_inter - ours:
            found.append("%s lacks %s, which every ShaderKeyword of Unity's multi-JSON graphs has"
                         % (what, sorted(keyword_inter - ours)))
        if ours - keyword_union - KEYWORD_7_ONLY:
            found.append("%s has %s, which no ShaderKeyword of Unity's has" % (what, sorted(ours - keyword_union - KEYWORD_7_ONLY)))
        for entry in data.get("m_Entries", []):
            if set(entry) != entry_keys[0] or set(entry) != entry_keys[1]:
                found.append("%s: entry %s has keys %s; Unity's KeywordEntry has %s" % (what, entry, sorted(entry), sorted(entry_keys[1])))
    return found


def fixed_slot_problems(graph: Graph, unity: UnityLegacy) -> List[str]:
    found = []
    for node in graph.nodes:
        if node.type not in FIXED_SLOT_NODES or node.type not in unity.slots:
            continue
        ours = {(s.id, s.type, s.data.get("m_SlotType")) for s in node.slots}
        expected = set.union(*unity.slots[node.type]) | EXTRA_FIXED_SLOTS.get(node.type, set())
        if ours != expected:
            found.append("%s: %s has slots %s; Unity's %s has %s" % (graph.name, node.label, sorted(ours - expected),
                                                                    short(node.type), sorted(expected - ours)))
    return found


# ---------------------------------------------------------------------------------------------
# Graph integrity


def slot_kind(type_name: str) -> str:
    if type_name in TEXTURE_SLOTS:
        return "texture"
    if type_name in SAMPLER_SLOTS:
        return "sampler"
    return "vector"


def integrity_problems(graph: Graph) -> List[str]:
    """Edges between existing nodes and slots of the right direction and kind, one edge per
    input, PropertyNodes of existing properties with the slot their property type gives."""
    found = []
    guids = [n.guid for n in graph.nodes]
    for g in sorted({g for g in guids if guids.count(g) > 1}):
        found.append("%s: node GUID %s is used by %d nodes" % (graph.name, g, guids.count(g)))
    for node in graph.nodes:
        ids = [s.id for s in node.slots]
        for i in sorted({i for i in ids if ids.count(i) > 1}):
            found.append("%s: %s has %d slots with id %s" % (graph.name, node.label, ids.count(i), i))
    inputs_seen = {}
    for e in graph.edges:
        out_node, in_node = graph.node(e.out_node), graph.node(e.in_node)
        what = "%s: edge %s:%s -> %s:%s" % (graph.name, e.out_node, e.out_slot, e.in_node, e.in_slot)
        if out_node is None:
            found.append("%s comes from node %s, which is not in the graph" % (what, e.out_node))
        if in_node is None:
            found.append("%s goes into node %s, which is not in the graph" % (what, e.in_node))
        if out_node is None or in_node is None:
            continue
        out_slot, in_slot = out_node.slot(e.out_slot), in_node.slot(e.in_slot)
        if out_slot is None:
            found.append("%s comes from slot %s of %s, which has no such slot" % (what, e.out_slot, out_node.label))
        elif not out_slot.is_output:
            found.append("%s comes from slot %s %r of %s, an input" % (what, e.out_slot, out_slot.name, out_node.label))
        if in_slot is None:
            found.append("%s goes into slot %s of %s, which has no such slot" % (what, e.in_slot, in_node.label))
        elif in_slot.is_output:
            found.append("%s goes into slot %s %r of %s, an output" % (what, e.in_slot, in_slot.name, in_node.label))
        if out_slot is not None and in_slot is not None and slot_kind(out_slot.type) != slot_kind(in_slot.type):
            found.append("%s connects a %s (%s) to a %s (%s)" % (what, slot_kind(out_slot.type), short(out_slot.type),
                                                                 slot_kind(in_slot.type), short(in_slot.type)))
        key = (e.in_node, e.in_slot)
        if key in inputs_seen:
            found.append("%s: input slot %s of %s has two edges" % (graph.name, e.in_slot, in_node.label))
        inputs_seen[key] = e
    properties = {}
    for type_name, data in graph.properties:
        g = data.get("m_Guid", {}).get("m_GuidSerialized")
        if g in properties:
            found.append("%s: property GUID %s is used twice" % (graph.name, g))
        properties[g] = (type_name, data)
    references = [d.get("m_OverrideReferenceName") for _, d in graph.properties + graph.keywords]
    for r in sorted({r for r in references if references.count(r) > 1}):
        found.append("%s: reference name %s is used by %d inputs" % (graph.name, r, references.count(r)))
    for node in graph.nodes_of(T + "PropertyNode"):
        g = node.data.get("m_PropertyGuidSerialized")
        if g not in properties:
            found.append("%s: %s refers to property %s, which the blackboard does not have" % (graph.name, node.label, g))
            continue
        type_name, data = properties[g]
        expected = PROPERTY_NODE_SLOT.get(type_name)
        if [(s.id, s.type, s.is_output) for s in node.slots] != [(0, expected, True)]:
            found.append("%s: %s of %s %s needs one output slot 0 of type %s, has %s"
                         % (graph.name, node.label, short(type_name), data.get("m_OverrideReferenceName"),
                            expected, [(s.id, short(s.type)) for s in node.slots]))
    return found


# ---------------------------------------------------------------------------------------------
# The Custom Function and its HLSL


def strip_comments(text: str) -> str:
    return re.sub(r"//[^\n]*", "", re.sub(r"/\*.*?\*/", "", text, flags=re.S))


def hlsl_overloads(text: str, name: str) -> List[List[Tuple[str, str, str]]]:
    """Every `void name(...)` definition: [(in/out, type, parameter name)]."""
    found = []
    for match in re.finditer(r"\bvoid\s+%s\s*\(([^)]*)\)\s*\{" % re.escape(name), strip_comments(text)):
        params = []
        for part in filter(str.strip, match.group(1).split(",")):
            words = part.split()
            direction = words.pop(0) if words[0] in ("in", "out", "inout") else "in"
            params.append((direction, words[0], words[1]))
        found.append(params)
    return found


def meta_guid(path: Path) -> Optional[str]:
    meta = Path(str(path) + ".meta")
    if not meta.is_file():
        return None
    match = re.search(r"^guid: ([0-9a-f]{32})$", meta.read_text(encoding="utf-8"), re.M)
    return match.group(1) if match else None


def custom_function_problems(graph: Graph, hlsl_text: str, hlsl_guid: str) -> List[str]:
    """Each Custom Function: File mode, the HLSL file's GUID, slot ids 0.. in order (inputs first),
    and a `<name>_float` and `<name>_half` whose parameters are the node's slots."""
    found = []
    for node in graph.nodes_of(T + "CustomFunctionNode"):
        what = "%s: %s" % (graph.name, node.label)
        name = node.data.get("m_FunctionName")
        if node.data.get("m_SourceType") != 0:
            found.append("%s: m_SourceType %s, not 0 (File)" % (what, node.data.get("m_SourceType")))
        if node.data.get("m_FunctionSource") != hlsl_guid:
            found.append("%s: m_FunctionSource %s is not the GUID of %s (%s)"
                         % (what, node.data.get("m_FunctionSource"), HLSL, hlsl_guid))
        ids = [s.id for s in node.slots]
        if ids != list(range(len(ids))):
            found.append("%s: slot ids %s are not 0..%d in order" % (what, ids, len(ids) - 1))
        directions = [s.is_output for s in node.slots]
        if directions != sorted(directions):
            found.append("%s: an input slot follows an output slot" % what)
        for s in node.slots:
            if s.data.get("m_ShaderOutputName") != s.name:
                found.append("%s: slot %s %r has m_ShaderOutputName %r" % (what, s.id, s.name, s.data.get("m_ShaderOutputName")))
            if s.type not in HLSL_OF_SLOT:
                found.append("%s: slot %s %r is a %s, which the HLSL check does not know" % (what, s.id, s.name, short(s.type)))
        for precision in ("float", "half"):
            function = "%s_%s" % (name, precision)
            overloads = hlsl_overloads(hlsl_text, function)
            if not overloads:
                found.append("%s: %s has no function %s" % (what, HLSL, function))
                continue
            expected = [("out" if s.is_output else "in", HLSL_OF_SLOT.get(s.type, "?"), s.name) for s in node.slots]

            def fits(params):
                if len(params) != len(expected):
                    return False
                for (d, t, n), (ed, et, en) in zip(params, expected):
                    # At half precision a float parameter is fine too (the _half entry points take
                    # the UV at float: a half UV loses vertex ids above 2048).
                    allowed = {et.format(p="float")} | ({et.format(p="half")} if precision == "half" else set())
                    if d != ed or n != en or t not in allowed:
                        return False
                return True

            if not any(fits(p) for p in overloads):
                found.append("%s: no %s in %s takes the node's slots %s; its overloads take %s"
                             % (what, function, HLSL, ", ".join("%s %s %s" % (d, t.format(p=precision), n) for d, t, n in expected),
                                " | ".join(", ".join("%s %s %s" % x for x in p) for p in overloads)))
    return found


# ---------------------------------------------------------------------------------------------
# Properties, keywords and the package's names


def package_property_names(root: Path = REPO_ROOT) -> Dict[str, str]:
    """{reference: where the package's C# names it}: the constants of ShaderPropertyNames.cs,
    and MaterialBuilder's colour targets (TargetTexture, TargetColor: the colour texture and colour a
    material gets)."""
    names = {}
    for match in re.finditer(r'const\s+string\s+(Target(?:Texture|Color))\s*=\s*"(\w+)"\s*;',
                             (root / MATERIAL_BUILDER).read_text(encoding="utf-8")):
        names[match.group(2)] = "MaterialBuilder.%s" % match.group(1)
    for match in re.finditer(r'public\s+const\s+string\s+(\w+)\s*=\s*"(\w+)"\s*;', (root / PROPERTY_NAMES).read_text(encoding="utf-8")):
        names[match.group(2)] = "ShaderPropertyNames.%s" % match.group(1)
    return names


SHADER_PROPERTY = re.compile(r'^\s*(?:\[[^\]]*\]\s*)*(_\w+)\s*\(\s*"([^"]*)"\s*,\s*(\w+)\s*\)\s*=\s*(.*?)\s*$', re.M)


def shader_properties(path: Path) -> Dict[str, Tuple[str, str, object]]:
    """{reference: (display name, ShaderLab type, default)} of a shader's Properties block."""
    text = Path(path).read_text(encoding="utf-8")
    block = text[text.index("Properties"):text.index("SubShader")]
    found = {}
    for name, display, kind, default in SHADER_PROPERTY.findall(block):
        if kind == "2D":
            found[name] = (display, kind, re.match(r'"(\w*)"', default).group(1))
        elif kind in ("Vector", "Color"):
            found[name] = (display, kind, tuple(float(v) for v in re.match(r"\(([^)]*)\)", default).group(1).split(",")))
        else:
            found[name] = (display, kind, float(default))
    return found


def f32(value: float) -> float:
    return struct.unpack("<f", struct.pack("<f", float(value)))[0]


def property_default(type_name: str, data: dict):
    value = data.get("m_Value")
    if type_name == T + "TextureShaderProperty":
        d = data.get("m_DefaultType")
        return TEXTURE_DEFAULTS[d] if isinstance(d, int) and 0 <= d < len(TEXTURE_DEFAULTS) else d
    if type_name == T + "ColorShaderProperty":
        return tuple(value.get(c) for c in "rgba")
    if type_name == T + "Vector4ShaderProperty":
        return tuple(value.get(c) for c in "xyzw")
    return value


def property_problems(graph: Graph, names: Dict[str, str], shader: Dict[str, tuple], shader_name: str) -> List[str]:
    """Each property: its reference a name of the package's and a property of the lit shader,
    with that property's type, display name and default."""
    found = []
    for type_name, data in graph.properties:
        reference = data.get("m_OverrideReferenceName")
        what = "%s: property %r (%s)" % (graph.name, data.get("m_Name"), reference)
        if reference not in names:
            found.append("%s: reference %s is not a name of the package's (%s, MaterialBuilder's colour targets)"
                         % (what, reference, PROPERTY_NAMES.name))
        if reference not in shader:
            found.append("%s: reference %s is not a property of %s" % (what, reference, shader_name))
            continue
        display, kind, default = shader[reference]
        if SHADERLAB_TYPE.get(type_name) != kind:
            found.append("%s: a %s, but %s declares a %s" % (what, short(type_name), shader_name, kind))
            continue
        if data.get("m_Name") != display:
            found.append("%s: display name %r, %s says %r" % (what, data.get("m_Name"), shader_name, display))
        ours = property_default(type_name, data)
        theirs = default if kind == "2D" else tuple(f32(v) for v in default) if isinstance(default, tuple) else f32(default)
        if ours != theirs:
            found.append("%s: default %r, %s's is %r" % (what, ours, shader_name, theirs))
        if not data.get("m_GeneratePropertyBlock"):
            found.append("%s: not exposed (m_GeneratePropertyBlock false): materials could not set it" % what)
    return found


def keyword_pragmas(graph: Graph) -> List[Tuple[str, List[str]]]:
    """The `#pragma` each keyword makes, as Shader Graph 7.7.1 builds it (ShaderKeyword.cs,
    GetKeywordDeclarationString; KeywordUtil.ToDeclarationString): (pragma, keywords)."""
    found = []
    for _, data in graph.keywords:
        definition = {0: "shader_feature", 1: "multi_compile"}.get(data.get("m_KeywordDefinition"), "predefined?")
        pragma = definition + ("_local" if data.get("m_KeywordScope") == 0 else "")
        reference = data.get("m_OverrideReferenceName") or data.get("m_DefaultReferenceName")
        if data.get("m_KeywordType") == 1:
            found.append((pragma, ["%s_%s" % (reference, e.get("referenceName")) for e in data.get("m_Entries", [])]))
        else:
            found.append((pragma, ["", reference]))
    return found


def keyword_problems(graph: Graph, groups: Iterable[Tuple[str, List[str]]], shader_name: str) -> List[str]:
    """The keywords make exactly the given keyword groups, none exposed on the material."""
    found = []
    ours = keyword_pragmas(graph)
    theirs = [(p, list(o)) for p, o in groups]
    for pragma, options in ours:
        if (pragma, options) not in theirs:
            found.append("%s: a keyword makes #pragma %s %s, which %s does not declare"
                         % (graph.name, pragma, " ".join(o or "_" for o in options), shader_name))
    for pragma, options in theirs:
        if (pragma, options) not in ours:
            found.append("%s: no keyword makes %s's #pragma %s %s" % (graph.name, shader_name, pragma, " ".join(o or "_" for o in options)))
    for _, data in graph.keywords:
        what = "%s: keyword %s" % (graph.name, data.get("m_OverrideReferenceName"))
        if data.get("m_GeneratePropertyBlock"):
            found.append("%s is exposed: the material would get a KeywordEnum property that resets it" % what)
        if data.get("m_IsEditable") is not False:
            found.append("%s is editable: Shader Graph 12+ exposes editable enum keywords of 7.x files on upgrade" % what)
        if data.get("m_KeywordType") == 1 and [e.get("id") for e in data.get("m_Entries", [])] != \
                list(range(1, len(data.get("m_Entries", [])) + 1)):
            found.append("%s: entry ids are not 1..n" % what)
        if not all(e.get("displayName") for e in data.get("m_Entries", [])):
            found.append("%s: an entry has no display name" % what)
    return found


# ---------------------------------------------------------------------------------------------
# The sub graph, the sample graph and how they meet


def subgraph_node_problems(graph: Graph, sub: Graph, sub_guid: str, sub_stem: str,
                           file_ids: Optional[Set[int]] = None) -> List[str]:
    """The graph's SubGraphNodes of the sub graph: the reference, the property mapping (ids as
    SubGraphNode derives them), slots matching the sub graph's properties and outputs, and the
    graph's own properties feeding them."""
    found = []
    nodes = [n for n in graph.nodes_of(T + "SubGraphNode")]
    if not nodes:
        return ["%s: no SubGraphNode" % graph.name]
    outputs = sub.nodes_of(T + "SubGraphOutputNode")
    out_slots = outputs[0].slots if outputs else []
    for node in nodes:
        what = "%s: %s" % (graph.name, node.label)
        try:
            reference = json.loads(node.data.get("m_SerializedSubGraph", ""))["subGraph"]
        except (ValueError, KeyError, TypeError):
            found.append("%s: m_SerializedSubGraph is not {subGraph: {fileID, guid, type}}" % what)
            continue
        if reference.get("guid") != sub_guid:
            found.append("%s refers to sub graph %s, not %s (%s)" % (what, reference.get("guid"), sub_guid, sub.name))
        if file_ids is not None and reference.get("fileID") not in file_ids:
            found.append("%s: fileID %s, Unity's legacy SubGraphNodes use %s" % (what, reference.get("fileID"), sorted(file_ids)))
        if reference.get("type") != 3:
            found.append("%s: reference type %s, not 3" % (what, reference.get("type")))
        if node.data.get("m_Name") != sub_stem:
            found.append("%s: m_Name %r, the sub graph is %s" % (what, node.data.get("m_Name"), sub_stem))
        guids = [d["m_Guid"]["m_GuidSerialized"] for _, d in sub.properties]
        if node.data.get("m_PropertyGuids") != guids:
            found.append("%s: m_PropertyGuids %s are not the sub graph's property GUIDs %s" % (what, node.data.get("m_PropertyGuids"), guids))
        ids = node.data.get("m_PropertyIds") or []
        if ids != [guid_hash(g) for g in guids]:
            found.append("%s: m_PropertyIds %s are not the properties' Guid.GetHashCode() %s" % (what, ids, [guid_hash(g) for g in guids]))
        expected = []
        for (type_name, data), slot_id in zip(sub.properties, ids):
            expected.append((slot_id, SUBGRAPH_INPUT_SLOT.get(type_name), INPUT, data.get("m_Name"), data.get("m_OverrideReferenceName")))
        expected += [(s.id, s.type, OUTPUT, s.name, s.data.get("m_ShaderOutputName")) for s in out_slots]
        ours = [(s.id, s.type, s.data.get("m_SlotType"), s.name, s.data.get("m_ShaderOutputName")) for s in node.slots]
        for slot in sorted(set(expected) - set(ours), key=str):
            found.append("%s lacks slot %s (id %s, %s, %s) that the sub graph gives it"
                         % (what, slot[3], slot[0], short(slot[1] or "?"), "output" if slot[2] else "input"))
        for slot in sorted(set(ours) - set(expected), key=str):
            found.append("%s has slot %s (id %s, %s) that the sub graph does not give it" % (what, slot[3], slot[0], short(slot[1])))
        # The graph declares each of the sub graph's properties and feeds it in.
        for (type_name, data), slot_id in zip(sub.properties, ids):
            reference_name = data.get("m_OverrideReferenceName")
            mine = graph.property_by_reference(reference_name)
            if mine is None or mine[0] != type_name:
                found.append("%s: the graph declares no %s %s for the sub graph's input" % (what, short(type_name), reference_name))
                continue
            sources = [graph.node(e.out_node) for e in graph.edges_into(node.guid, slot_id)]
            if not any(s is not None and s.type == T + "PropertyNode"
                       and s.data.get("m_PropertyGuidSerialized") == mine[1]["m_Guid"]["m_GuidSerialized"] for s in sources):
                found.append("%s: input %s is not fed by the graph's property %s" % (what, data.get("m_Name"), reference_name))
    return found


def source_of(graph: Graph, node: Node, slot_id: int) -> Optional[Tuple[Node, int]]:
    edges = graph.edges_into(node.guid, slot_id)
    if len(edges) != 1 or graph.node(edges[0].out_node) is None:
        return None
    return graph.node(edges[0].out_node), edges[0].out_slot


def subgraph_wiring_problems(sub: Graph) -> List[str]:
    """Every Custom Function input fed as the package expects: material properties from property
    nodes of the same name, UV3 from UV2 (the mesh's uv3), the bind normal and tangent in object
    space, the sampler left to Shader Graph's default; outputs to the Sub Graph's outputs; the
    function and the UV node at float precision."""
    found = []
    functions = sub.nodes_of(T + "CustomFunctionNode")
    outputs = sub.nodes_of(T + "SubGraphOutputNode")
    if len(functions) != 1 or len(outputs) != 1:
        return ["%s: needs one Custom Function and one Output node, has %d and %d" % (sub.name, len(functions), len(outputs))]
    function, output = functions[0], outputs[0]
    properties = {d["m_Guid"]["m_GuidSerialized"]: d for _, d in sub.properties}
    if function.data.get("m_Precision") != 1:
        found.append("%s: the Custom Function's precision is %s, not 1 (Float)" % (sub.name, function.data.get("m_Precision")))
    for s in function.slots:
        what = "%s: Custom Function input %s" % (sub.name, s.name)
        if s.is_output:
            continue
        source = source_of(sub, function, s.id)
        if s.name == "MapSampler":
            if sub.edges_into(function.guid, s.id):
                found.append("%s is connected; it should take Shader Graph's default sampler" % what)
            continue
        if source is None:
            found.append("%s has no (single) edge" % what)
            continue
        node, _ = source
        if s.name == "UV3":
            if node.type != T + "UVNode" or node.data.get("m_OutputChannel") != 2:
                found.append("%s comes from %s, not a UV node on channel 2 (UV2: the mesh's uv3)" % (what, node.label))
            elif node.data.get("m_Precision") != 1:
                found.append("%s: the UV node's precision is %s, not 1 (Float)" % (what, node.data.get("m_Precision")))
        elif s.name in ("BindNormal", "BindTangent"):
            kind = T + ("NormalVectorNode" if s.name == "BindNormal" else "TangentVectorNode")
            if node.type != kind or node.data.get("m_Space") != 0:
                found.append("%s comes from %s, not a %s in object space" % (what, node.label, short(kind)))
        else:
            prop = properties.get(node.data.get("m_PropertyGuidSerialized"))
            if node.type != T + "PropertyNode" or prop is None or prop.get("m_OverrideReferenceName") != "_" + s.name:
                found.append("%s comes from %s, not the property _%s" % (what, node.label, s.name))
    function_outputs = [s for s in function.slots if s.is_output]
    if [(s.name, s.type) for s in output.slots] != [(s.name, s.type) for s in function_outputs]:
        found.append("%s: the Output node's slots %s are not the function's outputs %s"
                     % (sub.name, [s.name for s in output.slots], [s.name for s in function_outputs]))
    for s in output.slots:
        source = source_of(sub, output, s.id)
        if source is None or source[0] is not function or function.slot(source[1]) is None \
                or function.slot(source[1]).name != s.name:
            found.append("%s: output %s is not fed by the function's %s" % (sub.name, s.name, s.name))
    return found


def sample_wiring_problems(graph: Graph, sub_outputs: List[str], alpha_clip: float) -> List[str]:
    """The sample graph: a PBR Master (opaque, one-sided, alpha clip at the hand-written
    shaders' cut-off) fed by the sub graph's Position/Normal/Tangent/Alpha, and Albedo =
    Sample Texture 2D(_MainTex, UV0) x _Color."""
    found = []
    masters = graph.nodes_of(T + "PBRMasterNode")
    subs = graph.nodes_of(T + "SubGraphNode")
    if len(masters) != 1 or len(subs) != 1:
        return ["%s: needs one PBR Master and one Sub Graph node, has %d and %d" % (graph.name, len(masters), len(subs))]
    master, sub = masters[0], subs[0]
    if graph.top.get("m_ActiveOutputNodeGuidSerialized") != master.guid:
        found.append("%s: the active output node is not the PBR Master" % graph.name)
    for key, value in (("m_SurfaceType", 0), ("m_TwoSided", False), ("m_Model", 1)):
        if master.data.get(key) != value:
            found.append("%s: the PBR Master's %s is %r, not %r" % (graph.name, key, master.data.get(key), value))
    sub_types = [s.get("typeInfo", {}).get("fullName") for s in master.data.get("m_SerializableSubShaders", [])]
    if sub_types != ["UnityEditor.Rendering.Universal.UniversalPBRSubShader"]:
        found.append("%s: the PBR Master's sub shaders are %s, not URP's UniversalPBRSubShader" % (graph.name, sub_types))
    threshold = master.slot(8)
    if threshold is None or threshold.data.get("m_Value") != alpha_clip or graph.edges_into(master.guid, 8):
        found.append("%s: AlphaClipThreshold (slot 8) is not an unconnected %s (alpha clip on)" % (graph.name, alpha_clip))
    wanted = {"Position": 9, "Normal": 10, "Tangent": 11, "Alpha": 7}
    for name in sub_outputs:
        slot = sub.slot_named(name)
        source = source_of(graph, master, wanted.get(name, -1))
        if slot is None or source is None or source[0] is not sub or source[1] != slot.id:
            found.append("%s: the PBR Master's slot %s is not fed by the sub graph's %s" % (graph.name, wanted.get(name), name))
    albedo = source_of(graph, master, 0)
    ok = False
    if albedo is not None and albedo[0].type == T + "MultiplyNode":
        multiply = albedo[0]
        a, b = source_of(graph, multiply, 0), source_of(graph, multiply, 1)
        refs = {d["m_Guid"]["m_GuidSerialized"]: d.get("m_OverrideReferenceName") for _, d in graph.properties}
        if a and b and a[0].type == T + "SampleTexture2DNode" and a[1] == 0 and b[0].type == T + "PropertyNode" \
                and refs.get(b[0].data.get("m_PropertyGuidSerialized")) == "_Color":
            texture = source_of(graph, a[0], 1)
            uv = a[0].slot(2)
            ok = (texture is not None and texture[0].type == T + "PropertyNode"
                  and refs.get(texture[0].data.get("m_PropertyGuidSerialized")) == "_MainTex"
                  and uv is not None and uv.data.get("m_Channel") == 0 and not graph.edges_into(a[0].guid, 2))
    if not ok:
        found.append("%s: Albedo is not Sample Texture 2D(_MainTex, UV0).RGBA x _Color" % graph.name)
    return found


def shader_name(graph: Graph) -> str:
    """The shader a .shadergraph imports as: m_Path + "/" + the file name without extension
    (ShaderGraphImporter.GetShaderText, 7.7.1 and 13.0.0)."""
    stem = graph.name.rsplit(".", 1)[0]
    return graph.top["m_Path"] + "/" + stem if graph.top.get("m_Path") else stem


@dataclass
class Context:
    """What the files are checked against."""
    hlsl_text: str
    hlsl_guid: str
    names: Dict[str, str]
    lit: Dict[str, tuple]
    unlit_groups: List[Tuple[str, List[str]]]
    sub_guid: str
    alpha_clip: float = 0.5
    unity: Optional[UnityLegacy] = None


def package_groups(shader) -> List[Tuple[str, List[str]]]:
    """A pass's keyword groups that the material sets and a Shader Graph declares: the package's
    own (not Unity's engine keywords), less the blend-mode group (_BLEND_*), whose work a
    graph's master node settings do."""
    return [(g.pragma, g.options) for g in shader.groups
            if not g.engine and not any(o.startswith("_BLEND_") for o in g.options)]


def check(sub: Graph, graph: Graph, ctx: Context) -> List[str]:
    """Every problem of the sub graph and the sample graph."""
    found = []
    for g in (sub, graph):
        found += integrity_problems(g)
        found += custom_function_problems(g, ctx.hlsl_text, ctx.hlsl_guid)
        found += property_problems(g, ctx.names, ctx.lit, LIT_SHADER.name)
        if ctx.unity is not None and ctx.unity.found:
            found += structure_problems(g, ctx.unity)
            found += keyword_field_problems(g, ctx.unity)
            found += fixed_slot_problems(g, ctx.unity)
    found += keyword_problems(sub, ctx.unlit_groups, UNLIT_SHADER.name)
    if graph.keywords:
        found.append("%s: declares keywords of its own; the sub graph's come with it" % graph.name)
    found += subgraph_wiring_problems(sub)
    outputs = [s.name for n in sub.nodes_of(T + "SubGraphOutputNode") for s in n.slots]
    found += sample_wiring_problems(graph, outputs, ctx.alpha_clip)
    file_ids = ctx.unity.subgraph_file_ids() if ctx.unity is not None and ctx.unity.found else None
    found += subgraph_node_problems(graph, sub, ctx.sub_guid, sub.name.rsplit(".", 1)[0], file_ids)
    return found
