#!/bin/sh
# Memory and size figures of meshprep on a closed 1M-triangle mesh: peak memory per input
# triangle, and asset bytes per triangle with and without Draco (from the JSON report).
# Usage: asset_figures.sh MESHPREP WORKDIR
set -eu
meshprep="$1"
work="$2"
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$work"
[ -f "$work/torus_1m.obj" ] || python3 "$here/make_torus.py" 1000 500 "$work/torus_1m.obj"
for mode in plain draco; do
  flag=""
  [ "$mode" = draco ] && flag="--draco"
  "$meshprep" build "$work/torus_1m.obj" -o "$work/$mode" $flag --json "$work/$mode.json" >/dev/null
  python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['scenes'][0]
print('%-6s asset %6.1f bytes/triangle, peak memory %6.0f bytes/triangle' % (sys.argv[2], s['assetBytesPerTriangle'], s['peakMemoryBytesPerTriangle']))
" "$work/$mode.json" "$mode"
done
