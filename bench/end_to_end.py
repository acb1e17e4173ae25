#!/usr/bin/env python3
"""End-to-end build speed and memory of meshprep against gltfpack on the same files, in
one run, each figure printed beside its target:
- a closed 1M-triangle OBJ with one light: at most 2x gltfpack's time, at most 400
  bytes of peak memory per input triangle, and an asset of at most 2x gltfpack's bytes;
- a messy 1M-triangle OBJ (10k holes, flipped faces, unwelded seams), which the repair
  must mend: at most 2x gltfpack's time;
- the closed OBJ with --shadow-lod auto: at most 3x the plain build's time, once, as its
  build takes a minute here.
Each tool runs RUNS times alternately; medians are reported. Usage: end_to_end.py
MESHPREP WORKDIR [RUNS]"""
import json
import os
import statistics
import subprocess
import sys
import time

meshprep, work = sys.argv[1], sys.argv[2]
runs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
here = os.path.dirname(os.path.abspath(__file__))
os.makedirs(work, exist_ok=True)


def ensure(name, *flags):
    path = os.path.join(work, name)
    if not os.path.exists(path):
        subprocess.run([sys.executable, os.path.join(here, "make_torus.py"), "1000", "500", path, *flags], check=True)
    return path


def timed(command):
    """Wall seconds and peak resident bytes of one child process (wait4's own rusage)."""
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(child.pid, 0)
    seconds = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("failed: %s\n%s" % (" ".join(command), child.stderr.read().decode()))
    return seconds, usage.ru_maxrss * 1024


def measure(obj, extra, runs=runs):
    triangles = 2 * 1000 * 500
    rows = {"gltfpack": [], "meshprep": []}
    for _ in range(runs):
        rows["gltfpack"].append(timed(["gltfpack", "-i", obj, "-o", os.path.join(work, "gltfpack.glb")]))
        rows["meshprep"].append(timed([meshprep, "build", obj, "-o", os.path.join(work, "meshprep.glb"),
                                       "--light", "0,30,0,0.5", *extra]))
    result = {}
    for tool, samples in rows.items():
        seconds = statistics.median(s for s, _ in samples)
        peak = max(m for _, m in samples)
        result[tool] = {"seconds": seconds, "secondsAll": [s for s, _ in samples],
                        "peakBytesPerTriangle": peak / triangles,
                        "trianglesPerSecond": triangles / seconds}
    result["timeRatio"] = result["meshprep"]["seconds"] / result["gltfpack"]["seconds"]
    for tool in ("gltfpack", "meshprep"):
        result[tool]["assetBytes"] = os.path.getsize(os.path.join(work, tool + ".glb"))
    result["bytesRatio"] = result["meshprep"]["assetBytes"] / result["gltfpack"]["assetBytes"]
    return result


report = {"runs": runs, "closed": measure(ensure("torus_1m.obj"), []),
          "messy": measure(ensure("torus_1m_messy.obj", "--messy"), []),
          "closedShadowLod": measure(ensure("torus_1m.obj"), ["--shadow-lod", "auto"], runs=1)}
closed, messy, lod = report["closed"], report["messy"], report["closedShadowLod"]
lod_over_plain = lod["meshprep"]["seconds"] / closed["meshprep"]["seconds"]
report["shadowLodOverPlainBuild"] = lod_over_plain
# Each target once: (key, what, figure, limit, unit).
TARGETS = [
    ("timeAtMost2xGltfpack", "closed 1M time / gltfpack's", closed["timeRatio"], 2.0, "x"),
    ("peakAtMost400BytesPerTriangle", "closed 1M peak memory per triangle",
     closed["meshprep"]["peakBytesPerTriangle"], 400, " B"),
    ("assetAtMost2xGltfpack", "closed 1M asset bytes / gltfpack's", closed["bytesRatio"], 2.0, "x"),
    ("messyTimeAtMost2xGltfpack", "messy 1M time / gltfpack's", messy["timeRatio"], 2.0, "x"),
    ("shadowLodAtMost3xPlainBuild", "closed 1M --shadow-lod auto / plain build", lod_over_plain,
     3.0, "x"),
]
report["targets"] = {key: figure <= limit for key, _, figure, limit, _ in TARGETS}
for name, r in (("closed 1M", closed), ("messy 1M", messy), ("LOD 1M", lod)):
    for tool in ("gltfpack", "meshprep"):
        t = r[tool]
        print("%-9s %-8s %6.2f s (median of %d)  %8.2f M tri/s  peak %5.0f B/triangle"
              % (name, tool, t["seconds"], len(t["secondsAll"]), t["trianglesPerSecond"] / 1e6,
                 t["peakBytesPerTriangle"]))
    print("%-9s meshprep / gltfpack time: %.2fx" % (name, r["timeRatio"]))
for key, what, figure, limit, unit in TARGETS:
    print("target: %-44s %8.2f%s  (at most %g%s)  %s"
          % (what, figure, unit, limit, unit, "met" if report["targets"][key] else "MISSED"))
with open(os.path.join(work, "end_to_end.json"), "w") as out:
    json.dump(report, out, indent=2)
