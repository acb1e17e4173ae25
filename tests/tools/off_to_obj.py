#!/usr/bin/env python3
"""Rewrites an OFF mesh as OBJ, unchanged (same vertices, same polygons, same order), so
that tools reading only OBJ (gltfpack, draco_encoder) see the very same model.
Usage: off_to_obj.py IN.off OUT.obj"""
import sys


def read_off(path):
    """A plain OFF file's vertices (each three number strings, as written) and polygons
    (lists of vertex indices). Exits naming the file for anything else."""
    tokens = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                tokens.extend(line.split())
    if not tokens or not tokens[0].endswith("OFF"):
        sys.exit("%s: not an OFF file" % path)
    if tokens[0] != "OFF":  # e.g. COFF or NOFF: colours or normals follow each vertex
        sys.exit("%s: only plain OFF is read, found %s" % (path, tokens[0]))
    rest = tokens[1:]
    nv, nf = int(rest[0]), int(rest[1])
    at = 3
    vertices = []
    for _ in range(nv):
        vertices.append(tuple(rest[at:at + 3]))
        at += 3
    polygons = []
    for _ in range(nf):
        n = int(rest[at])
        polygons.append([int(i) for i in rest[at + 1:at + 1 + n]])
        at += 1 + n
    return vertices, polygons


def main():
    vertices, polygons = read_off(sys.argv[1])
    with open(sys.argv[2], "w") as out:
        out.write("# converted from %s by wedgebake tests/tools/off_to_obj.py\n" % sys.argv[1].split("/")[-1])
        for vertex in vertices:
            out.write("v %s %s %s\n" % vertex)
        for polygon in polygons:
            out.write("f " + " ".join(str(i + 1) for i in polygon) + "\n")


if __name__ == "__main__":
    main()
