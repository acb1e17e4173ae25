#!/usr/bin/env python3
"""Writes a closed torus of 2 * NU * NV triangles as OBJ, for the memory, size and
end-to-end figures of `make bench`. With --messy it plants the defects of real exports:
every 97th face dropped (holes), every 13th face reversed (inconsistent orientation) and
every vertex written twice with the faces split between the copies (unwelded seams).
Usage: make_torus.py NU NV OUT.obj [--messy]"""
import math
import sys

nu, nv, path = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
messy = "--messy" in sys.argv[4:]
with open(path, "w") as out:
    out.write("# torus %d x %d%s (wedgebake bench/make_torus.py)\n" % (nu, nv, " messy" if messy else ""))
    for copy in range(2 if messy else 1):
        for i in range(nu):
            u = 2 * math.pi * i / nu
            for j in range(nv):
                v = 2 * math.pi * j / nv
                r = 10 + 3 * math.cos(v)
                out.write("v %.7f %.7f %.7f\n" % (r * math.cos(u), r * math.sin(u), 3 * math.sin(v)))
    face = 0

    def at(i, j):
        copy = (face % 2) * nu * nv if messy else 0
        return copy + (i % nu) * nv + (j % nv) + 1

    for i in range(nu):
        for j in range(nv):
            for t in ((at(i, j), at(i + 1, j), at(i + 1, j + 1)), (at(i, j), at(i + 1, j + 1), at(i, j + 1))):
                face += 1
                if messy and face % 97 == 0:
                    continue
                if messy and face % 13 == 0:
                    t = (t[0], t[2], t[1])
                out.write("f %d %d %d\n" % t)
