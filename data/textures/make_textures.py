#!/usr/bin/env python3
"""Writes softbox.png, the light texture of the demo's textured ama4d table and softbox scene.

A 32x32 grey-scale PNG made by this project: a rectangular softbox with a brighter
centre strip and darker rim, the kind of emission profile AAM03's textured lights
model. Pure standard library (zlib), so it needs nothing beyond python3.
"""
import os
import struct
import zlib

SIZE = 32


def texel(x, y):
    u = (x + 0.5) / SIZE * 2 - 1
    v = (y + 0.5) / SIZE * 2 - 1
    rim = max(abs(u), abs(v))
    value = 0.35 + 0.65 * max(0.0, 1 - abs(v) * 2.2) if rim < 0.92 else 0.08
    return int(round(255 * min(1.0, value)))


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


rows = b"".join(b"\x00" + bytes(texel(x, y) for x in range(SIZE)) for y in range(SIZE))
png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 0, 0, 0, 0)) +
       chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))
# The demo's softbox scene needs the texture beside it (a glTF light's texture must lie in
# the glTF's own folder), so the same bytes go there too.
HERE = os.path.dirname(os.path.abspath(__file__))
for folder in (HERE, os.path.join(HERE, "..", "scenes")):
    with open(os.path.join(folder, "softbox.png"), "wb") as out:
        out.write(png)
