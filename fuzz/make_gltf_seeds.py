#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_gltf: a small GLB and a .gltf with an embedded (data: URI)
buffer, each a 3x3-vertex grid with indices, normals and two morph targets (one dense, one
sparse) named in mesh.extras.targetNames, in a two-node hierarchy. The 6 MB ICT head would
make every fuzz iteration slow; these exercise the same loader paths in a few hundred bytes.
Usage: fuzz/make_gltf_seeds.py fuzz/corpus/fuzz_gltf"""
import base64, json, struct, sys
from pathlib import Path

out = Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)

positions = [(x, y, 0.0) for y in range(3) for x in range(3)]
indices = []
for y in range(2):
    for x in range(2):
        a = y * 3 + x
        indices += [a, a + 1, a + 3, a + 1, a + 4, a + 3]
normals = [(0.0, 0.0, 1.0)] * 9
jaw = [(0.0, -0.5 if p[1] == 0 else 0.0, 0.0) for p in positions]  # dense target
sparse_idx = [4]
sparse_val = [(0.0, 0.0, 0.3)]

def f32(vs):
    return b"".join(struct.pack("<3f", *v) for v in vs)

chunks = [f32(positions), struct.pack("<%dH" % len(indices), *indices), f32(normals), f32(jaw),
          struct.pack("<%dH" % len(sparse_idx), *sparse_idx), f32(sparse_val)]
buf, views = b"", []
for c in chunks:
    while len(buf) % 4:
        buf += b"\0"
    views.append({"buffer": 0, "byteOffset": len(buf), "byteLength": len(c)})
    buf += c

lo = [min(p[i] for p in positions) for i in range(3)]
hi = [max(p[i] for p in positions) for i in range(3)]
doc = {
    "asset": {"version": "2.0", "copyright": "aubs-studio fuzz seed (GPL-3.0-or-later)"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"children": [1], "translation": [0, 1, 0]}, {"mesh": 0, "scale": [2, 2, 2]}],
    "meshes": [{"name": "face", "extras": {"targetNames": ["jawOpen", "mouthSmile_L"]},
                "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 2}, "indices": 1, "material": 0,
                                "targets": [{"POSITION": 3}, {"POSITION": 4}]}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.5, 1.0]}}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 9, "type": "VEC3", "min": lo, "max": hi},
        {"bufferView": 1, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        {"bufferView": 2, "componentType": 5126, "count": 9, "type": "VEC3"},
        {"bufferView": 3, "componentType": 5126, "count": 9, "type": "VEC3"},
        {"componentType": 5126, "count": 9, "type": "VEC3",
         "sparse": {"count": 1, "indices": {"bufferView": 4, "componentType": 5123},
                    "values": {"bufferView": 5}}},
    ],
    "bufferViews": views,
}

glb_doc = dict(doc, buffers=[{"byteLength": len(buf)}])
js = json.dumps(glb_doc, separators=(",", ":")).encode()
js += b" " * (-len(js) % 4)
bin_ = buf + b"\0" * (-len(buf) % 4)
glb = (struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + 8 + len(bin_))
       + struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(bin_), b"BIN\0") + bin_)
(out / "grid_two_targets.glb").write_bytes(glb)

gltf_doc = dict(doc, buffers=[{"byteLength": len(buf),
                               "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}])
(out / "grid_two_targets.gltf").write_text(json.dumps(gltf_doc, indent=1))
