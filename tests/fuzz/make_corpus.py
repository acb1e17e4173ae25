#!/usr/bin/env python3
"""Writes the seed corpus of the asset-reader fuzzer from one valid asset: the asset,
truncations, bit flips in the JSON and BIN chunks, and edits of counts and indices.
Usage: make_corpus.py ASSET.glb OUTDIR (deterministic: seeded)."""
import json
import os
import random
import struct
import sys

data = open(sys.argv[1], "rb").read()
out = sys.argv[2]
os.makedirs(out, exist_ok=True)
rng = random.Random(2026)
seeds = {"valid": data, "empty": b"", "header_only": data[:12], "half": data[: len(data) // 2]}
for i in range(24):
    damaged = bytearray(data)
    for _ in range(1 + i % 4):
        damaged[rng.randrange(len(damaged))] ^= 1 << rng.randrange(8)
    seeds["flip%02d" % i] = bytes(damaged)
for key in (b'"vertexCount":', b'"triangleCount":', b'"edgeCount":', b'"treeNode":', b'"loopCount":', b'"depth":'):
    at = data.find(key)
    if at >= 0:
        at += len(key)
        seeds["huge_" + key.decode().strip('":')] = data[:at] + b"9" + data[at:]
# Loop offsets that pass "at least 3 edges" only by wrapping round 2^32 ([0, 0xFFFFFFFE,
# ...]): the second offset of the first table with two loops, rewritten in place.
json_length = struct.unpack_from("<I", data, 12)[0]
document = json.loads(data[20:20 + json_length])
bin_start = 20 + json_length + 8
tables = [t for t in document["extensions"]["WEDGE_shadow_asset"].get("loops") or [] if t["loopCount"] >= 2]
if tables:
    view = document["bufferViews"][tables[0]["offsets"]]
    at = bin_start + view.get("byteOffset", 0) + 4
    seeds["loop_offsets_wrap"] = data[:at] + struct.pack("<I", 0xFFFFFFFE) + data[at + 4:]
for name, blob in seeds.items():
    with open(os.path.join(out, name + ".glb"), "wb") as f:
        f.write(blob)
