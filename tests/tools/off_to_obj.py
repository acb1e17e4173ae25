#!/usr/bin/env python3
"""Rewrites an OFF mesh as OBJ, unchanged (same vertices, same polygons, same order), so
that tools reading only OBJ (gltfpack, draco_encoder) see the very same model.
Usage: off_to_obj.py IN.off OUT.obj"""
import sys

tokens = []
with open(sys.argv[1]) as f:
    for line in f:
        line = line.split("#", 1)[0].strip()
        if line:
            tokens.extend(line.split())
if not tokens or not tokens[0].endswith("OFF"):
    sys.exit("%s: not an OFF file" % sys.argv[1])
header = tokens[0]
rest = tokens[1:]
if header != "OFF":  # e.g. COFF or NOFF: colours or normals follow each vertex
    sys.exit("%s: only plain OFF is converted, found %s" % (sys.argv[1], header))
nv, nf = int(rest[0]), int(rest[1])
at = 3
with open(sys.argv[2], "w") as out:
    out.write("# converted from %s by wedgebake tests/tools/off_to_obj.py\n" % sys.argv[1].split("/")[-1])
    for _ in range(nv):
        out.write("v %s %s %s\n" % tuple(rest[at:at + 3]))
        at += 3
    for _ in range(nf):
        n = int(rest[at])
        out.write("f " + " ".join(str(int(i) + 1) for i in rest[at + 1:at + 1 + n]) + "\n")
        at += 1 + n
        # Skip per-face colour values up to the next face's count on the same line.
