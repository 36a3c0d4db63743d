#!/usr/bin/env python3
"""Writes tests/gltf-rules/: one small glTF file per rule of Facet's glTF validation (docs/gltf.md), and
cases.json, the verdict and message each must produce. tests/unit/content/GltfRuleTest.cpp imports every file
and checks it; the fuzz targets use the files as seeds.

Every file starts from the same valid one-triangle model and breaks (or stretches) one thing. Run it again after
adding a case; the output is deterministic, so an unchanged case leaves its file byte for byte the same.

    tools/gltf-rule-corpus.py            # writes tests/gltf-rules/
"""
import base64
import copy
import json
import pathlib
import struct
import zlib

OUT = pathlib.Path(__file__).resolve().parent.parent / "tests" / "gltf-rules"

# Three float3 positions (0,0,0) (1,0,0) (0,1,0), then three uint16 indices 0 1 2 and two bytes of padding.
POSITIONS = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
INDICES = struct.pack("<3H", 0, 1, 2) + b"\0\0"
DATA = POSITIONS + INDICES
def png_1x1():
    """A 1x1 PNG of one white RGB pixel (PNG specification: signature, IHDR, IDAT, IEND), so that textured cases decode."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    header = struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(b"\0\xff\xff\xff")) + chunk(b"IEND", b"")


PNG = png_1x1()


def data_uri(data, media="application/octet-stream"):
    return "data:%s;base64,%s" % (media, base64.b64encode(data).decode())


def base():
    """A valid model: one node with the triangle, one camera node, one point light, one textured material."""
    return {
        "asset": {"version": "2.0", "generator": "tools/gltf-rule-corpus.py"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2]}],
        "nodes": [
            {"mesh": 0, "name": "triangle"},
            {"camera": 0, "translation": [0.3, 0.3, 2.0]},
            {"translation": [0, 1, 1], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        ],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 5.0}]}},
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0.0}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987}],
        "images": [{"uri": data_uri(PNG, "image/png")}],
        "buffers": [{"byteLength": len(DATA), "uri": data_uri(DATA)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36, "target": 34962},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6, "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    }


def glb(doc, bin_data=DATA, json_pad=True, chunks=None, version=2, extra=b"", length=None):
    """A .glb of `doc` with buffer 0 in the BIN chunk (its uri removed). `chunks` replaces the chunk list."""
    doc = copy.deepcopy(doc)
    if doc.get("buffers") and bin_data is not None:
        doc["buffers"][0].pop("uri", None)
    text = json.dumps(doc, separators=(",", ":")).encode()
    if json_pad:
        text += b" " * (-len(text) % 4)
    if chunks is None:
        chunks = [(b"JSON", text)]
        if bin_data is not None:
            chunks.append((b"BIN\0", bin_data + b"\0" * (-len(bin_data) % 4)))
    body = b"".join(struct.pack("<I", len(d)) + t + d for t, d in chunks)
    total = 12 + len(body) if length is None else length
    return b"glTF" + struct.pack("<II", version, total) + body + extra


CASES = []


def case(name, verdict, pointer, rule, message, content):
    """verdict: refuse (the import fails with this pointer, rule and message), warn (it loads, warning so),
    info (it loads, noting so), ok (it loads; no warning names the rule)."""
    CASES.append({"name": name, "verdict": verdict, "pointer": pointer, "rule": rule, "message": message, "content": content})


def doc(mutate):
    d = base()
    mutate(d)
    return d


# ---------------------------------------------------------------------------------------------- the valid base
case("valid", "ok", "", "", "", base())

# --------------------------------------------------------------------------------------------- JSON and asset
case("json-syntax", "refuse", "", "json-syntax", "malformed JSON", json.dumps(base())[:-20].encode())
case("json-bom", "warn", "", "json-bom", "byte order mark", b"\xef\xbb\xbf" + json.dumps(base()).encode())
case("asset-missing", "refuse", "/asset", "asset-version", "asset object", doc(lambda d: d.pop("asset")))
case("asset-version-1", "refuse", "/asset/version", "asset-version", "only glTF 2.x", doc(lambda d: d["asset"].update(version="1.0")))
case("asset-min-version", "refuse", "/asset/minVersion", "asset-version", "needs glTF 2.1", doc(lambda d: d["asset"].update(minVersion="2.1")))
case("asset-version-2-1", "ok", "", "asset-version", "", doc(lambda d: d["asset"].update(version="2.1")))
case("schema-min-items", "warn", "/animations", "schema-min-items", "treated as absent", doc(lambda d: d.update(animations=[])))
case("schema-type", "warn", "/nodes/0/name", "schema-type", "expected a string, found a number", doc(lambda d: d["nodes"][0].update(name=7)))

# ------------------------------------------------------------------------------------------------ references
case("scene-out-of-range", "refuse", "/scene", "reference-range", "scene 4 does not exist", doc(lambda d: d.update(scene=4)))
case("scene-node-out-of-range", "refuse", "/scenes/0/nodes/3", "reference-range", "node 9 does not exist",
     doc(lambda d: d["scenes"][0]["nodes"].append(9)))
case("node-mesh-out-of-range", "refuse", "/nodes/0/mesh", "reference-range", "mesh 3 does not exist", doc(lambda d: d["nodes"][0].update(mesh=3)))
case("node-camera-out-of-range", "refuse", "/nodes/1/camera", "reference-range", "camera 2 does not exist",
     doc(lambda d: d["nodes"][1].update(camera=2)))
case("node-child-out-of-range", "refuse", "/nodes/0/children/0", "reference-range", "node 8 does not exist",
     doc(lambda d: d["nodes"][0].update(children=[8])))
case("node-light-out-of-range", "refuse", "/nodes/2/extensions/KHR_lights_punctual/light", "reference-range", "light 5 does not exist",
     doc(lambda d: d["nodes"][2]["extensions"]["KHR_lights_punctual"].update(light=5)))
case("accessor-view-out-of-range", "refuse", "/accessors/0/bufferView", "reference-range", "bufferView 6 does not exist",
     doc(lambda d: d["accessors"][0].update(bufferView=6)))
case("view-buffer-out-of-range", "refuse", "/bufferViews/1/buffer", "reference-range", "buffer 2 does not exist",
     doc(lambda d: d["bufferViews"][1].update(buffer=2)))
case("attribute-out-of-range", "refuse", "/meshes/0/primitives/0/attributes/NORMAL", "reference-range", "accessor 7 does not exist",
     doc(lambda d: d["meshes"][0]["primitives"][0]["attributes"].update(NORMAL=7)))
case("indices-out-of-range", "refuse", "/meshes/0/primitives/0/indices", "reference-range", "accessor 5 does not exist",
     doc(lambda d: d["meshes"][0]["primitives"][0].update(indices=5)))
case("material-out-of-range", "warn", "/meshes/0/primitives/0/material", "reference-range", "the default material is used",
     doc(lambda d: d["meshes"][0]["primitives"][0].update(material=4)))
case("texture-index-out-of-range", "warn", "/materials/0/pbrMetallicRoughness/baseColorTexture/index", "reference-range",
     "the placeholder texture is used", doc(lambda d: d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(index=3)))
case("texture-source-out-of-range", "warn", "/textures/0/source", "reference-range", "the placeholder texture is used",
     doc(lambda d: d["textures"][0].update(source=2)))
case("texture-sampler-out-of-range", "warn", "/textures/0/sampler", "reference-range", "repeat and trilinear filtering are used",
     doc(lambda d: d["textures"][0].update(sampler=5)))

# ------------------------------------------------------------------------------------------------ node graph
def scene_lists_child(d):
    d["nodes"][0]["children"] = [1]
case("node-scene-root", "refuse", "/scenes/0/nodes/1", "node-scene-root", "another node's child", doc(scene_lists_child))


def cycle(d):
    d["scenes"][0]["nodes"] = [0]
    d["nodes"][0]["children"] = [1]
    d["nodes"][1]["children"] = [2]
    d["nodes"][2]["children"] = [1]
case("node-graph-cycle", "refuse", "/nodes/1", "node-graph", "cyclic", doc(cycle))


def two_parents(d):
    d["scenes"][0]["nodes"] = [0, 1]
    d["nodes"][0]["children"] = [2]
    d["nodes"][1]["children"] = [2]
case("node-graph-two-parents", "refuse", "/nodes/2", "node-graph", "more than one parent", doc(two_parents))
case("node-transform-shear", "refuse", "/nodes/0/matrix", "node-transform", "shear",
     doc(lambda d: d["nodes"][0].update(matrix=[1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])))
case("node-matrix-and-trs", "warn", "/nodes/0", "node-matrix-and-trs", "the matrix is used",
     doc(lambda d: d["nodes"][0].update(matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], translation=[1, 2, 3])))
case("node-rotation-unit", "warn", "/nodes/0/rotation", "node-rotation-unit", "normalised", doc(lambda d: d["nodes"][0].update(rotation=[0, 0, 0, 2])))

# ------------------------------------------------------------------------------------- buffers, views, accessors
case("buffer-byte-length", "refuse", "/buffers/0/byteLength", "schema-required", "byteLength of at least 1",
     doc(lambda d: d["buffers"][0].pop("byteLength")))
case("buffer-data-read", "refuse", "/buffers/0", "buffer-data", "holds no data", doc(lambda d: d["buffers"][0].pop("uri")))
case("buffer-data-unread", "info", "/buffers/1", "buffer-data", "nothing reads it", doc(lambda d: d["buffers"].append({"byteLength": 1024})))
case("view-required", "refuse", "/bufferViews/0/buffer", "schema-required", "needs its buffer", doc(lambda d: d["bufferViews"][0].pop("buffer")))
case("view-bounds", "refuse", "/bufferViews/1", "buffer-view-bounds", "run past the end of buffer 0",
     doc(lambda d: d["bufferViews"][1].update(byteLength=60)))
case("view-stride-zero", "warn", "/bufferViews/0/byteStride", "buffer-view-stride", "read as tightly packed",
     doc(lambda d: d["bufferViews"][0].update(byteStride=0)))
case("view-target", "warn", "/bufferViews/0/target", "schema-enum", "unknown target", doc(lambda d: d["bufferViews"][0].update(target=1)))
case("accessor-required", "refuse", "/accessors/0", "schema-required", "componentType, count and type", doc(lambda d: d["accessors"][0].pop("type")))
case("accessor-component-type", "refuse", "/accessors/0/componentType", "schema-enum", "unknown componentType 5130",
     doc(lambda d: d["accessors"][0].update(componentType=5130)))
case("accessor-type", "refuse", "/accessors/0/type", "schema-enum", "unknown type", doc(lambda d: d["accessors"][0].update(type="VEC5")))
case("accessor-count-zero", "refuse", "/accessors/1/count", "accessor-count", "outside [1,", doc(lambda d: d["accessors"][1].update(count=0)))
case("accessor-bounds", "refuse", "/accessors/1", "accessor-bounds", "need 8 bytes of bufferView 1, which has 6",
     doc(lambda d: d["accessors"][1].update(count=4)))


def short_stride(d):
    d["bufferViews"][0]["byteStride"] = 8
case("accessor-stride-short", "refuse", "/accessors/0", "accessor-bounds", "shorter than an element", doc(short_stride))
case("accessor-byte-offset", "warn", "/accessors/2/byteOffset", "accessor-byte-offset", "without a bufferView",
     doc(lambda d: d["accessors"].append({"componentType": 5126, "count": 3, "type": "VEC2", "byteOffset": 4})))


def misaligned(d):
    d["bufferViews"].append({"buffer": 0, "byteOffset": 2, "byteLength": 24})
    d["accessors"].append({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"})
    d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2
case("accessor-alignment", "warn", "/accessors/2/byteOffset", "accessor-alignment", "read unaligned", doc(misaligned))
case("accessor-normalized", "warn", "/accessors/0/normalized", "accessor-normalized", "only byte and short",
     doc(lambda d: d["accessors"][0].update(normalized=True)))
case("accessor-min-max-length", "warn", "/accessors/0/max", "accessor-min-max", "2 values for 3 components",
     doc(lambda d: d["accessors"][0].update(max=[1, 1])))
case("accessor-min-max-values", "warn", "/accessors/0/max/0", "accessor-min-max", "the data is used",
     doc(lambda d: d["accessors"][0].update(max=[2, 1, 0])))
case("accessor-position-bounds", "warn", "/accessors/0", "accessor-position-bounds", "must give min and max",
     doc(lambda d: (d["accessors"][0].pop("min"), d["accessors"][0].pop("max"))))


def sparse_count(d):
    d["accessors"][0]["sparse"] = {"count": 5, "indices": {"bufferView": 1, "componentType": 5123}, "values": {"bufferView": 0}}
case("accessor-sparse", "refuse", "/accessors/0/sparse/count", "accessor-sparse", "outside [1, 3]", doc(sparse_count))

# ---------------------------------------------------------------------------------------------------- meshes
case("mesh-primitives", "refuse", "/meshes/0/primitives", "schema-required", "needs its primitives", doc(lambda d: d["meshes"][0].pop("primitives")))
case("mesh-attributes", "refuse", "/meshes/0/primitives/0/attributes", "schema-required", "needs its attributes",
     doc(lambda d: d["meshes"][0]["primitives"][0].pop("attributes")))
case("mesh-mode", "refuse", "/meshes/0/primitives/0/mode", "schema-enum", "unknown mode 9", doc(lambda d: d["meshes"][0]["primitives"][0].update(mode=9)))
case("mesh-attribute-type", "refuse", "/meshes/0/primitives/0/attributes/POSITION", "mesh-attribute-type", "must be VEC3",
     doc(lambda d: d["accessors"][0].update(type="VEC2", min=[0, 0], max=[1, 1])))


def short_normals(d):
    d["accessors"].append({"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3"})
    d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2
case("mesh-attribute-count", "refuse", "/meshes/0/primitives/0/attributes/NORMAL", "mesh-attribute-count", "2 elements where POSITION has 3",
     doc(short_normals))


def uint_texcoords(d):
    d["accessors"].append({"bufferView": 0, "componentType": 5125, "count": 3, "type": "VEC2"})
    d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2
case("mesh-texcoord-component", "warn", "/meshes/0/primitives/0/attributes/TEXCOORD_0", "mesh-attribute-type", "read by its componentType",
     doc(uint_texcoords))
case("mesh-indices-type", "refuse", "/meshes/0/primitives/0/indices", "mesh-indices-type", "SCALAR unsigned",
     doc(lambda d: d["accessors"][1].update(componentType=5122)))


def index_past_end(d):
    d["buffers"][0]["uri"] = data_uri(POSITIONS + struct.pack("<3H", 0, 1, 7) + b"\0\0")
case("mesh-indices-range", "refuse", "/meshes/0/primitives/0/indices", "mesh-indices-range", "past the vertex count", doc(index_past_end))


def nan_position(d):
    d["buffers"][0]["uri"] = data_uri(struct.pack("<9f", 0, 0, 0, float("inf"), 0, 0, 0, 1, 0) + INDICES)
    d["accessors"][0].pop("min")
    d["accessors"][0].pop("max")
case("mesh-finite", "refuse", "/meshes/0/primitives/0/attributes/POSITION", "mesh-finite", "not finite", doc(nan_position))


def no_position(d):
    d["meshes"][0]["primitives"].append({"attributes": {"NORMAL": 0}})
case("mesh-position-missing", "warn", "/meshes/0/primitives/1/attributes", "mesh-position-missing", "skipped", doc(no_position))


def degenerate_unused(d):
    # A second mesh, used by no node, whose one triangle has zero area: skipped with a warning, not a refusal.
    d["buffers"].append({"byteLength": 42, "uri": data_uri(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 2, 0, 0) + struct.pack("<3H", 0, 1, 2))})
    d["bufferViews"].append({"buffer": 1, "byteOffset": 0, "byteLength": 36})
    d["bufferViews"].append({"buffer": 1, "byteOffset": 36, "byteLength": 6})
    d["accessors"].append({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [2, 0, 0]})
    d["accessors"].append({"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"})
    d["meshes"].append({"primitives": [{"attributes": {"POSITION": 2}, "indices": 3}]})
case("mesh-degenerate", "warn", "/meshes/1/primitives/0", "mesh-degenerate", "zero area; the primitive is skipped", doc(degenerate_unused))


def four_indices(d):
    d["buffers"][0]["uri"] = data_uri(POSITIONS + struct.pack("<4H", 0, 1, 2, 0))
    d["accessors"][1]["count"] = 4
    d["bufferViews"][1]["byteLength"] = 8
case("mesh-triangle-count", "warn", "/meshes/0/primitives/0", "mesh-triangle-count", "do not make whole triangles", doc(four_indices))
case("mesh-points-lines", "warn", "/meshes/0/primitives/1", "mesh-points-lines", "not drawn",
     doc(lambda d: d["meshes"][0]["primitives"].append({"attributes": {"POSITION": 0}, "mode": 1})))
case("mesh-empty", "warn", "/meshes/1/primitives", "schema-min-items", "draws nothing", doc(lambda d: d["meshes"].append({"primitives": []})))

# ---------------------------------------------------------------------------------- materials, textures, images
case("material-factor-range", "warn", "/materials/0/pbrMetallicRoughness/metallicFactor", "material-factor-range", "clamped",
     doc(lambda d: d["materials"][0]["pbrMetallicRoughness"].update(metallicFactor=1.5)))
case("material-alpha-mode", "warn", "/materials/0/alphaMode", "schema-enum", "OPAQUE is used", doc(lambda d: d["materials"][0].update(alphaMode="GLASS")))


def negative_emission(d):
    d["extensionsUsed"].append("KHR_materials_emissive_strength")
    d["materials"][0]["extensions"] = {"KHR_materials_emissive_strength": {"emissiveStrength": -2.0}}
case("material-emissive-strength", "warn", "/materials/0/extensions/KHR_materials_emissive_strength/emissiveStrength",
     "material-emissive-strength", "1 is used", doc(negative_emission))
case("texture-info-index", "warn", "/materials/0/normalTexture/index", "schema-required", "needs its index",
     doc(lambda d: d["materials"][0].update(normalTexture={"scale": 1.0})))
case("texture-source", "warn", "/textures/0", "texture-source", "the placeholder texture is used", doc(lambda d: d["textures"][0].pop("source")))
case("image-undecodable", "warn", "/images/0", "image-undecodable", "could not be decoded",
     doc(lambda d: d["images"][0].update(uri=data_uri(b"not an image at all", "image/png"))))
case("image-source", "warn", "/images/0", "image-source", "neither a uri nor a bufferView", doc(lambda d: d["images"][0].pop("uri")))
case("image-uri-and-view", "warn", "/images/0", "image-source", "both a uri and a bufferView; the uri is used",
     doc(lambda d: d["images"][0].update(bufferView=0, mimeType="image/png")))
case("image-view-out-of-range", "warn", "/images/0/bufferView", "reference-range", "the placeholder texture is used",
     doc(lambda d: (d["images"][0].pop("uri"), d["images"][0].update(bufferView=9, mimeType="image/png"))))
case("image-missing", "warn", "/materials/0/pbrMetallicRoughness/baseColorTexture", "image-missing", "could not be read",
     doc(lambda d: d["images"][0].update(uri="missing.png")))
def wide_image(d):
    # 16385 x 1: one texel past the largest texture side Facet accepts (and still a small file).
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 16385, 1, 8, 0, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(b"\0" + b"\x80" * 16385)) + chunk(b"IEND", b""))
    d["images"][0]["uri"] = data_uri(png, "image/png")
case("image-size", "refuse", "/materials/0/pbrMetallicRoughness/baseColorTexture", "image-size", "larger than 16384", doc(wide_image))
case("sampler-filter", "warn", "/samplers/0/minFilter", "schema-enum", "trilinear is used", doc(lambda d: d["samplers"][0].update(minFilter=1234)))

# ------------------------------------------------------------------------------------------- cameras, lights
case("camera-type", "refuse", "/cameras/0/type", "camera-type", "perspective", doc(lambda d: d["cameras"][0].update(type="fisheye")))
case("camera-object", "refuse", "/cameras/0/perspective", "camera-type", "needs its perspective object", doc(lambda d: d["cameras"][0].pop("perspective")))
case("camera-yfov", "refuse", "/cameras/0/perspective/yfov", "camera-perspective", "in (0, pi)",
     doc(lambda d: d["cameras"][0]["perspective"].update(yfov=0.0)))
case("camera-znear", "refuse", "/cameras/0/perspective/znear", "camera-perspective", "greater than 0",
     doc(lambda d: d["cameras"][0]["perspective"].update(znear=0.0)))
case("camera-zfar", "warn", "/cameras/0/perspective/zfar", "camera-perspective", "Facet renders to infinity",
     doc(lambda d: d["cameras"][0]["perspective"].update(zfar=0.05)))


def orthographic(d):
    d["cameras"].append({"type": "orthographic", "orthographic": {"xmag": 0.0, "ymag": 1.0, "znear": 0.0, "zfar": 10.0}})
case("camera-orthographic", "warn", "/cameras/1/orthographic/xmag", "camera-orthographic", "non-zero", doc(orthographic))
case("unsupported-orthographic-camera", "warn", "/cameras/1", "unsupported-orthographic-camera", "1 orthographic camera dropped",
     doc(lambda d: d["cameras"].append({"type": "orthographic", "orthographic": {"xmag": 1.0, "ymag": 1.0, "znear": 0.0, "zfar": 10.0}})))


def light(**fields):
    def mutate(d):
        d["extensions"]["KHR_lights_punctual"]["lights"][0].update(fields)
    return doc(mutate)
case("light-type", "refuse", "/extensions/KHR_lights_punctual/lights/0/type", "light-type", "\"point\", \"spot\"", light(type="area"))
case("light-intensity", "warn", "/extensions/KHR_lights_punctual/lights/0/intensity", "light-intensity", "0 is used", light(intensity=-3.0))
case("light-range", "warn", "/extensions/KHR_lights_punctual/lights/0/range", "light-range", "unlimited", light(range=0.0))
case("light-color", "warn", "/extensions/KHR_lights_punctual/lights/0/color", "light-color", "clamped", light(color=[2.0, 0.5, 0.5]))
case("light-spot-cones", "warn", "/extensions/KHR_lights_punctual/lights/0/spot", "light-spot-cones", "clamped into that order",
     light(type="spot", spot={"innerConeAngle": 0.8, "outerConeAngle": 0.4}))
case("light-directional-range", "info", "/extensions/KHR_lights_punctual/lights/0/range", "light-range", "has no range",
     light(type="directional", range=10.0))

# ------------------------------------------------------------------------------------------------ extensions
case("extension-required-unsupported", "refuse", "/extensionsRequired/0", "extension-required-unsupported", "EXT_meshopt_compression",
     doc(lambda d: (d["extensionsUsed"].append("EXT_meshopt_compression"), d.update(extensionsRequired=["EXT_meshopt_compression"]))))
case("extension-unsupported", "warn", "/extensionsUsed/1", "extension-unsupported", "EXT_texture_webp is not supported",
     doc(lambda d: d["extensionsUsed"].append("EXT_texture_webp")))
case("extension-required-not-used", "warn", "/extensionsRequired/0", "extension-required-not-used", "not listed in extensionsUsed",
     doc(lambda d: d.update(extensionsRequired=["KHR_texture_transform"])))
case("extension-undeclared", "warn", "/extensions/KHR_lights_punctual", "extension-undeclared", "read anyway",
     doc(lambda d: d.pop("extensionsUsed")))


def misplaced(d):
    d["extensionsUsed"].append("KHR_texture_transform")
    d["nodes"][0]["extensions"] = {"KHR_texture_transform": {"offset": [0.5, 0.0]}}
case("extension-misplaced", "warn", "/nodes/0/extensions/KHR_texture_transform", "extension-misplaced", "does not belong here", doc(misplaced))

# ------------------------------------------------------------------------------------ unsupported features
def animation(d):
    d["animations"] = [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                        "samplers": [{"input": 0, "output": 0}]}]
case("unsupported-animation", "warn", "/animations", "unsupported-animation", "1 animation dropped", doc(animation))


def skin(d):
    d["skins"] = [{"joints": [0]}]
case("unsupported-skin", "warn", "/skins", "unsupported-skin", "1 skin dropped", doc(skin))


def morph(d):
    d["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 0}]
case("unsupported-morph-targets", "warn", "/meshes/0/primitives/0/targets", "unsupported-morph-targets", "morph targets of 1 primitive dropped",
     doc(morph))

# --------------------------------------------------------------------- accepted although tinygltf refuses them
def percent_encoded(d):
    d["buffers"][0]["uri"] = "data:application/octet-stream," + "".join("%%%02X" % b for b in DATA)
case("data-uri-percent-encoded", "info", "/buffers/0/uri", "data-uri", "percent-encoded", doc(percent_encoded))
case("data-uri-media-type", "info", "/buffers/0/uri", "data-uri", "decoded by Facet",
     doc(lambda d: d["buffers"][0].update(uri=data_uri(DATA, "application/x-custom"))))

# ------------------------------------------------------------------------------------------------ containers
case("glb-valid", "ok", "", "", "", glb(base()))
case("glb-header-version", "refuse", "", "glb-header", "container version 1", glb(base(), version=1))
case("glb-truncated", "refuse", "", "glb-header", "truncated", glb(base(), length=10000))
case("glb-json-first", "refuse", "", "glb-json-chunk", "the first chunk must be JSON",
     glb(base(), chunks=[(b"BIN\0", DATA + b"\0" * (-len(DATA) % 4))]))
case("glb-bin-duplicate", "refuse", "", "glb-bin-chunk", "second BIN chunk",
     glb(base(), chunks=[(b"JSON", b"{}  "), (b"BIN\0", DATA + b"\0\0"), (b"BIN\0", DATA + b"\0\0")]))
case("glb-bin-short", "refuse", "/buffers/0", "glb-bin-buffer", "bytes are the BIN chunk's", glb(base(), bin_data=DATA[:20]))


def build_special():
    """Containers whose chunk lists need the finished JSON."""
    d = copy.deepcopy(base())
    d["buffers"][0].pop("uri")
    text = json.dumps(d, separators=(",", ":")).encode()
    padded = text + b" " * (-len(text) % 4)
    binc = DATA + b"\0" * (-len(DATA) % 4)
    def assemble(chunks, extra=b"", inside=b""):
        """`inside`: raw bytes after the chunks that the header's length counts; `extra`: bytes past that length."""
        body = b"".join(struct.pack("<I", len(c)) + t + c for t, c in chunks) + inside
        return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body + extra
    case("glb-chunk", "refuse", "", "glb-chunk", "only 4 follow", assemble([(b"JSON", padded)], inside=struct.pack("<I", 64) + b"BIN\0" + b"1234"))
    case("glb-trailing-bytes", "warn", "", "glb-header", "bytes after the length", assemble([(b"JSON", padded), (b"BIN\0", binc)]) + b"\0" * 8)
    case("glb-unknown-chunk", "info", "", "glb-unknown-chunk", "unknown type", assemble([(b"JSON", padded), (b"BIN\0", binc), (b"XTRA", b"1234")]))
    unaligned = padded + b" "  # one byte past a multiple of 4
    case("glb-chunk-alignment", "warn", "", "glb-chunk-alignment", "not a multiple of 4", assemble([(b"JSON", unaligned), (b"BIN\0", binc)]))
    case("glb-unknown-chunk-second", "info", "", "glb-unknown-chunk", "unknown type",
         assemble([(b"JSON", padded), (b"XTRA", b"1234"), (b"BIN\0", binc)]))
    d2 = copy.deepcopy(d)
    d2["buffers"].append({"byteLength": 4096})
    text2 = json.dumps(d2, separators=(",", ":")).encode()
    case("glb-second-buffer-without-uri", "info", "/buffers/1", "buffer-data", "nothing reads it",
         assemble([(b"JSON", text2 + b" " * (-len(text2) % 4)), (b"BIN\0", binc)]))


build_special()


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for old in OUT.glob("*.gl*"):
        old.unlink()
    manifest = []
    for c in CASES:
        content = c["content"]
        binary = isinstance(content, bytes) and content.startswith(b"glTF")
        name = c["name"] + (".glb" if binary else ".gltf")
        if isinstance(content, dict):
            content = (json.dumps(content, indent=1) + "\n").encode()
        (OUT / name).write_bytes(content)
        manifest.append({k: c[k] for k in ("verdict", "pointer", "rule", "message")} | {"file": name})
    (OUT / "cases.json").write_text(json.dumps(manifest, indent=1) + "\n")
    print("wrote %d cases to %s" % (len(manifest), OUT))


if __name__ == "__main__":
    main()
