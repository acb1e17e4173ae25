#!/usr/bin/env python3
"""Writes a closed torus of 2 * NU * NV triangles as OBJ, for the memory and size figures
of `make bench`. Usage: make_torus.py NU NV OUT.obj"""
import math
import sys

nu, nv, path = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
with open(path, "w") as out:
    out.write("# torus %d x %d (wedgebake bench/make_torus.py)\n" % (nu, nv))
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            r = 10 + 3 * math.cos(v)
            out.write("v %.7f %.7f %.7f\n" % (r * math.cos(u), r * math.sin(u), 3 * math.sin(v)))
    at = lambda i, j: (i % nu) * nv + (j % nv) + 1
    for i in range(nu):
        for j in range(nv):
            out.write("f %d %d %d\nf %d %d %d\n" % (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)))
