#!/usr/bin/env python3
"""Writes the seed corpus of one fuzz target from valid inputs: the inputs themselves,
truncations, bit flips, and edits aimed at the checks each reader makes.

Usage: make_corpus.py asset ASSET.glb OUTDIR
       make_corpus.py scene SCENE.json... OUTDIR
       make_corpus.py table TABLE.exr... OUTDIR
       make_corpus.py cache ENTRY.wcache... OUTDIR
       make_corpus.py wedge_light OUTDIR
Deterministic (seeded), so a replay failure in `make test` reproduces."""
import json
import os
import random
import struct
import sys

rng = random.Random(2026)


def damaged_copies(name, data, flips=24):
    """The input, empty, its first 12 bytes, its first half, and `flips` copies with 1 to 4
    bits flipped."""
    seeds = {name: data, name + "_empty": b"", name + "_head": data[:12], name + "_half": data[: len(data) // 2]}
    for i in range(flips):
        damaged = bytearray(data)
        for _ in range(1 + i % 4):
            damaged[rng.randrange(len(damaged))] ^= 1 << rng.randrange(8)
        seeds["%s_flip%02d" % (name, i)] = bytes(damaged)
    return seeds


def asset_seeds(path):
    data = open(path, "rb").read()
    seeds = damaged_copies("asset", data)
    for key in (b'"vertexCount":', b'"triangleCount":', b'"edgeCount":', b'"treeNode":', b'"loopCount":', b'"depth":'):
        at = data.find(key)
        if at >= 0:
            at += len(key)
            seeds["huge_" + key.decode().strip('":')] = data[:at] + b"9" + data[at:]
    # Loop offsets that pass "at least 3 edges" only by wrapping round 2^32 ([0, 0xFFFFFFFE,
    # ...]): the second offset of the first table with two loops, rewritten in place.
    json_length = struct.unpack_from("<I", data, 12)[0]
    document = json.loads(data[20 : 20 + json_length])
    bin_start = 20 + json_length + 8
    tables = [t for t in document["extensions"]["WEDGE_shadow_asset"].get("loops") or [] if t["loopCount"] >= 2]
    if tables:
        view = document["bufferViews"][tables[0]["offsets"]]
        at = bin_start + view.get("byteOffset", 0) + 4
        seeds["loop_offsets_wrap"] = data[:at] + struct.pack("<I", 0xFFFFFFFE) + data[at + 4 :]
    return seeds


def scene_seeds(path):
    """Each scene, damaged, plus values each reader check must refuse: overflow (1e999),
    products and differences that leave double range, out-of-range counts, wrong types,
    missing members and nesting past the limit."""
    name = os.path.splitext(os.path.basename(path))[0]
    text = open(path, "rb").read()
    seeds = damaged_copies(name, text, flips=8)
    scene = json.loads(text)
    edits = {
        "radius_overflow": lambda s: s["light"].__setitem__("radius", "1e999"),
        "radius_negative": lambda s: s["light"].__setitem__("radius", -1),
        "centre_short": lambda s: s["light"].__setitem__("center", [0, 0]),
        "no_receivers": lambda s: s.pop("receivers"),
        "receivers_empty": lambda s: s.__setitem__("receivers", {"points": []}),
        "grid_huge": lambda s: s.__setitem__("receivers", {"grid": {"z": 0, "min": [0, 0], "max": [1, 1], "n": 1 << 40}}),
        "grid_extent_overflow": lambda s: s.__setitem__(
            "receivers", {"grid": {"z": 0, "min": [-1e308, 0], "max": [1e308, 1], "n": 3}}
        ),
        "loop_short": lambda s: s.__setitem__("loops", [[[0, 0, 1], [1, 0, 1]]]),
        "loop_string": lambda s: s.__setitem__("loops", [[[0, 0, 1], [1, 0, 1], [0, "1", 1]]]),
    }
    if "meshes" in scene:
        edits["mesh_scale_overflow"] = lambda s: s["meshes"][0].update(scale=1e308, translate=[1.5e308, 0, 0])
        edits["mesh_missing"] = lambda s: s["meshes"][0].__setitem__("file", "no_such.obj")
        edits["mesh_not_a_mesh"] = lambda s: s["meshes"][0].__setitem__("file", "../meshes/make_meshes.py")
    for edit, apply in edits.items():
        edited = json.loads(text)
        apply(edited)
        # "1e999" is written bare, as a number token that overflows double.
        seeds[name + "_" + edit] = json.dumps(edited).replace('"1e999"', "1e999").encode()
    seeds[name + "_deep"] = b'{"light": ' + b"[" * 100000 + b"]" * 100000 + b"}"
    return seeds


def table_seeds(path):
    """Each table, damaged, plus header edits: an unknown kind and format version, dims
    that disagree with the data window, and a channel retyped to UINT (OpenEXR's channel
    list stores each name, then its pixel type as int32: 0 UINT, 1 HALF, 2 FLOAT)."""
    name = os.path.splitext(os.path.basename(path))[0]
    data = open(path, "rb").read()
    seeds = damaged_copies(name, data)

    def string_value(attribute):
        """Offset of the attribute's string value and its length, or None."""
        at = data.find(attribute + b"\0string\0")
        if at < 0:
            return None
        at += len(attribute) + len(b"\0string\0")
        return at + 4, struct.unpack_from("<i", data, at)[0]

    kind = string_value(b"wedge.kind")
    if kind:
        seeds[name + "_kind"] = data[: kind[0]] + b"x" + data[kind[0] + 1 :]
    version_at = data.find(b"wedge.formatVersion\0int\0")
    if version_at >= 0:
        at = version_at + len(b"wedge.formatVersion\0int\0") + 4
        seeds[name + "_version"] = data[:at] + struct.pack("<i", 2) + data[at + 4 :]
    # A string attribute that claims 1.7 GB: OpenEXR sized its buffer from the field
    # before reading (table_reader_fuzz's first find).
    light = string_value(b"wedge.light")
    if light:
        seeds[name + "_attribute_size"] = data[: light[0] - 4] + struct.pack("<I", 0x6C000004) + data[light[0] :]
    dims = string_value(b"wedge.dims")
    if dims:
        seeds[name + "_dims"] = data[: dims[0]] + b"9" * dims[1] + data[dims[0] + dims[1] :]
    # A channel list whose size field is short by 4: OpenEXR reads the list to its end and
    # then the rest of the header out of step (table_reader_fuzz's second find).
    chlist_at = data.find(b"channels\0chlist\0")
    if chlist_at >= 0:
        at = chlist_at + len(b"channels\0chlist\0")
        size = struct.unpack_from("<i", data, at)[0]
        seeds[name + "_chlist_size"] = data[:at] + struct.pack("<i", size - 4) + data[at + 4 :]
    channels_at = data.find(b"channels\0chlist\0")
    if channels_at >= 0:
        type_at = data.find(b"\0", channels_at + len(b"channels\0chlist\0") + 4) + 1
        seeds[name + "_uint"] = data[:type_at] + struct.pack("<i", 0) + data[type_at + 4 :]
    return seeds


def cache_seeds(path):
    """Each entry, damaged (the fuzz target seals every input with its own hash, so flips
    reach the body's readers), plus a report size past the body and a geometry array that
    claims more elements than the entry holds."""
    name = os.path.basename(path).split(".")[0][:12]
    data = open(path, "rb").read()
    seeds = damaged_copies(name, data, flips=12)
    body = 12 + 2 * 64
    if len(data) >= body + 8:
        json_size = struct.unpack_from("<Q", data, body)[0]
        seeds[name + "_json_size"] = data[:body] + struct.pack("<Q", json_size + 10**9) + data[body + 8 :]
        geometry = body + 8 + json_size
        if len(data) >= geometry + 10:
            # The positions' count, after the closed and LOD flags.
            seeds[name + "_positions_huge"] = data[: geometry + 2] + struct.pack("<Q", 2**62) + data[geometry + 10 :]
    return seeds


def wedge_light_seeds():
    """extras objects with a wedgeLight of each shape, and edits each check must refuse:
    wrong types, signs and sizes past float's range, a texture escaping its folder, a
    shape that does not exist, and nesting past the limit."""
    valid = {
        "rect": {"shape": "rect", "size": [1.2, 0.8], "range": 10},
        "rect_textured": {"shape": "rect", "size": [1, 1], "texture": "softbox.png"},
        "sphere": {"shape": "sphere", "radius": 0.5},
    }
    edits = {
        "size_huge": {"shape": "rect", "size": [1.7e308, 1.7e308]},
        "size_large": {"shape": "rect", "size": [1e30, 1e30]},
        "size_negative": {"shape": "rect", "size": [1, -2]},
        "size_short": {"shape": "rect", "size": [1]},
        "size_strings": {"shape": "rect", "size": ["1", "1"]},
        "radius_zero": {"shape": "sphere", "radius": 0},
        "radius_huge": {"shape": "sphere", "radius": 1e300},
        "range_negative": {"shape": "rect", "size": [1, 1], "range": -1},
        "texture_escape": {"shape": "rect", "size": [1, 1], "texture": "../../etc/passwd"},
        "texture_number": {"shape": "rect", "size": [1, 1], "texture": 7},
        "shape_tube": {"shape": "tube"},
        "not_an_object": [1, 2, 3],
    }
    seeds = {}
    for name, light in {**valid, **edits}.items():
        seeds["light_" + name] = json.dumps({"wedgeLight": light}).encode()
    seeds["light_overflow"] = b'{"wedgeLight": {"shape": "rect", "size": [1e999, 1]}}'
    seeds["light_deep"] = b'{"wedgeLight": ' + b"[" * 100000 + b"]" * 100000 + b"}"
    for name, blob in list(seeds.items())[:3]:
        seeds.update(damaged_copies(name, blob, flips=6))
    return seeds


def main():
    kind, inputs, out = sys.argv[1], sys.argv[2:-1], sys.argv[-1]
    os.makedirs(out, exist_ok=True)
    if kind == "wedge_light":
        batches = [wedge_light_seeds()]
    else:
        make = {"asset": asset_seeds, "scene": scene_seeds, "table": table_seeds, "cache": cache_seeds}[kind]
        batches = [make(path) for path in inputs]
    for seeds in batches:
        for name, blob in seeds.items():
            with open(os.path.join(out, name + ".seed"), "wb") as f:
                f.write(blob)


main()
