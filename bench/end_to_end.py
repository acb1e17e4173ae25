#!/usr/bin/env python3
"""End-to-end build speed and memory of meshprep against gltfpack on the same files, in
one run: a closed 1M-triangle OBJ with one light, where meshprep must
take at most 2x gltfpack's time and at most 400 bytes of peak memory per input triangle;
and a messy 1M-triangle OBJ (holes, flipped faces, unwelded seams) that needs CGAL's
repair, reported as throughput. Then the closed OBJ with --shadow-lod auto (target:
still at most 2x gltfpack's time), once, as its build takes minutes here. Each
tool runs RUNS times alternately; medians are reported. Usage: end_to_end.py MESHPREP
WORKDIR [RUNS]"""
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
    return result


report = {"runs": runs, "closed": measure(ensure("torus_1m.obj"), []),
          "messy": measure(ensure("torus_1m_messy.obj", "--messy"), []),
          "closedShadowLod": measure(ensure("torus_1m.obj"), ["--shadow-lod", "auto"], runs=1)}
closed, messy, lod = report["closed"], report["messy"], report["closedShadowLod"]
report["targets"] = {
    "timeAtMost2xGltfpack": closed["timeRatio"] <= 2.0,
    "peakAtMost400BytesPerTriangle": closed["meshprep"]["peakBytesPerTriangle"] <= 400,
    "shadowLodTimeAtMost2xGltfpack": lod["timeRatio"] <= 2.0,
}
for name, r in (("closed 1M", closed), ("messy 1M", messy), ("LOD 1M", lod)):
    for tool in ("gltfpack", "meshprep"):
        t = r[tool]
        print("%-9s %-8s %6.2f s (median of %d)  %8.2f M tri/s  peak %5.0f B/triangle"
              % (name, tool, t["seconds"], len(t["secondsAll"]), t["trianglesPerSecond"] / 1e6,
                 t["peakBytesPerTriangle"]))
    print("%-9s meshprep / gltfpack time: %.2fx" % (name, r["timeRatio"]))
print("targets (closed 1M, one light): time <= 2x gltfpack: %s; peak <= 400 B/triangle: %s; "
      "with --shadow-lod auto, time <= 2x gltfpack: %s"
      % tuple("met" if report["targets"][k] else "MISSED"
              for k in ("timeAtMost2xGltfpack", "peakAtMost400BytesPerTriangle", "shadowLodTimeAtMost2xGltfpack")))
with open(os.path.join(work, "end_to_end.json"), "w") as out:
    json.dump(report, out, indent=2)
