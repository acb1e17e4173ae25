#!/usr/bin/env python3
"""Incremental rebuilds through the caster cache (meshprep --cache): a 256-caster scene
built clean (no cache), then with a cold cache, then again with a warm cache after one
caster changed. Target: the rebuild costs at most 10% of the clean build; its asset is
byte-identical to a clean build of the changed scene. Two scenes:
- --shadow-lod off: each caster a torus with holes that CGAL's repair must fill, under a
  far light. Preparing a caster is cheap next to reading the scene and writing its 100 MB
  asset, which a rebuild pays in full.
- --shadow-lod auto: each caster the libcgal-demo elephant (ELEPHANT.off), 1 m tall,
  under a 2 m light 8 m up, where each caster gets a shadow proxy and simplification is
  most of a clean build. (The tori's millimetre tolerances under the far light leave
  them no proxy.) The changed elephant is 5% taller.
Each timing is the median of RUNS, but the LOD case runs once: each of its builds takes
minutes here, and its share (about 1%) is far from the target either way. Usage:
cache_rebuild.py MESHPREP WORKDIR ELEPHANT.off [RUNS]"""
import base64
import filecmp
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "data", "scenes"))
import make_gltf_scene as gltf  # noqa: E402

sys.path.insert(0, os.path.join(HERE, "..", "tests", "tools"))
from off_to_obj import read_off  # noqa: E402

meshprep, work, elephant_path = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
runs = int(sys.argv[4]) if len(sys.argv) > 4 else 3
os.makedirs(work, exist_ok=True)


def holed_torus(k, changed):
    points, triangles = gltf.torus(0.4, 0.12 + (0.02 if changed else 0), 48, 24)
    # Every 97th triangle removed: small holes, each filled again by repair.
    return points, [t for i, t in enumerate(triangles) if (i + k) % 97 != 0]


def standing_elephant():
    """The elephant's points scaled to 1 m tall, centred in x and z, on y = 0."""
    vertices, polygons = read_off(elephant_path)
    points = [tuple(float(c) for c in v) for v in vertices]
    lo = [min(p[a] for p in points) for a in range(3)]
    hi = [max(p[a] for p in points) for a in range(3)]
    scale = 1 / (hi[1] - lo[1])
    centre = [(lo[a] + hi[a]) / 2 for a in range(3)]
    scan = [((p[0] - centre[0]) * scale, (p[1] - lo[1]) * scale, (p[2] - centre[2]) * scale) for p in points]
    triangles = [(p[0], p[k], p[k + 1]) for p in polygons for k in range(1, len(p) - 1)]
    return scan, triangles


ELEPHANT = standing_elephant()


def elephant(k, changed):
    points, triangles = ELEPHANT
    if changed:
        points = [(x, 1.05 * y, z) for x, y, z in points]
    return points, triangles


# Per scene: the caster of index k (changed or not), the grid's spacing, and the light.
SCENES = {"off": (holed_torus, 1.2, (2, 15, 3), 0.5), "auto": (elephant, 2.0, (2, 8, 3), 2.0)}


def write_scene(name, lod, changed_caster):
    caster, spacing, light, radius = SCENES[lod]
    casters = [(caster(k, k == changed_caster), (spacing * ((k % 16) - 7.5), 0.5 if lod == "off" else 0,
                                                 spacing * ((k // 16) - 7.5)))
               for k in range(256)]
    meshes, nodes = gltf.casters_over_ground(casters, 8 * spacing + 2)
    nodes.append(gltf.light_node("sun", 0, light))
    path = os.path.join(work, name)
    gltf.write_gltf(path, nodes, list(range(len(nodes))), meshes, [gltf.point_light("sun", radius)])
    # As an exporter writes it: the buffer in a .bin beside the .gltf, not a data: URI.
    document = json.load(open(path))
    blob = base64.b64decode(document["buffers"][0]["uri"].split(",", 1)[1])
    with open(path + ".bin", "wb") as out:
        out.write(blob)
    document["buffers"][0]["uri"] = os.path.basename(path) + ".bin"
    with open(path, "w") as out:
        json.dump(document, out)
    return path


def timed(arguments):
    start = time.perf_counter()
    subprocess.run([meshprep, "build", *arguments], check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def measure(lod, runs):
    """Clean, cold-cache and one-changed rebuild timings with --shadow-lod LOD, RUNS each."""
    flags = ["--shadow-lod", lod]
    scene = write_scene("scene.gltf", lod, -1)
    clean = statistics.median(timed([scene, "-o", os.path.join(work, "clean.glb"), *flags])
                              for _ in range(runs))
    cold, warm = [], []
    for _ in range(runs):
        cache = os.path.join(work, "cache-" + lod)
        shutil.rmtree(cache, ignore_errors=True)
        scene = write_scene("scene.gltf", lod, -1)
        cold.append(timed([scene, "-o", os.path.join(work, "cold.glb"), "--cache", cache, *flags]))
        scene = write_scene("scene.gltf", lod, 100)  # one caster changed
        warm.append(timed([scene, "-o", os.path.join(work, "rebuilt.glb"), "--cache", cache,
                           "--json", os.path.join(work, "rebuilt.json"), *flags]))
    subprocess.run([meshprep, "build", scene, "-o", os.path.join(work, "changed_clean.glb"), *flags],
                   check=True, stdout=subprocess.DEVNULL)
    meshes = json.load(open(os.path.join(work, "rebuilt.json")))["scenes"][0]["meshes"]
    report = {
        "cleanSeconds": clean,
        "coldCacheSeconds": statistics.median(cold),
        "rebuildOneChangedSeconds": statistics.median(warm),
        "castersFromCache": sum(m["cached"] for m in meshes),
        "proxies": sum(m["shadowLod"]["proxyTriangles"] > 0 for m in meshes),
        "rebuildOverClean": statistics.median(warm) / clean,
        "byteIdentical": filecmp.cmp(os.path.join(work, "rebuilt.glb"),
                                     os.path.join(work, "changed_clean.glb"), shallow=False),
    }
    report["targets"] = {"rebuildAtMostTenthOfClean": report["rebuildOverClean"] <= 0.1,
                         "byteIdentical": report["byteIdentical"]}
    return report


print(json.dumps({"casters": 256, "shadowLodOff": measure("off", runs), "shadowLodAuto": measure("auto", 1)},
                 indent=2))
