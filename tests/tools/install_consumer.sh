#!/bin/sh
# Installs wedgebake from BUILD into a scratch prefix, builds tests/consumer against the
# installed CMake package alone (no path into the source or build tree), and reads ASSET
# with it: the tables must keep the asset format's rules (the consumer checks them, and
# must catch a stored table broken on purpose), every mesh and light it prints must match
# `meshprep info --json` and the same scene stored as version 3, a missing file must exit
# 2 with the file named, and the three tools must be installed and run.
# COMPILER and FLAGS (optional) are the build's C++ compiler and the flags its libraries
# need at the consumer's compile and link (the sanitizers of `make sanitize`).
# ASSET is data/scenes/courtyard.gltf as `meshprep build` writes it.
# Usage: install_consumer.sh SOURCE BUILD WORK ASSET [COMPILER [FLAGS]]
set -eu
source_dir="$1" build_dir="$2" work="$3" asset="$4" compiler="${5:-c++}" flags="${6:-}"
rm -rf "$work" && mkdir -p "$work"
work="$(cd "$work" && pwd)" asset="$(cd "$(dirname "$asset")" && pwd)/$(basename "$asset")"
cmake --install "$build_dir" --prefix "$work/prefix" >"$work/install.log"
for tool in lutgen meshprep wedgeview; do
  "$work/prefix/bin/$tool" --version | grep -q "wedgebake $tool" || { echo "$tool not installed"; exit 1; }
done
[ ! -e "$work/prefix/include/wedgebake/formats/detail" ] || { echo "private headers installed"; exit 1; }
# The consumer is copied out so that nothing in it can reach the source tree.
cp -r "$source_dir/tests/consumer" "$work/consumer"
cmake -S "$work/consumer" -B "$work/consumer-build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer-build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
"$work/consumer-build/read_asset" "$asset" >"$work/read.txt"
"$work/prefix/bin/meshprep" info "$asset" --json "$work/info.json" >/dev/null
python3 - "$work/info.json" "$work/read.txt" <<'PY'
import json, sys
info = json.load(open(sys.argv[1]))
expected = [f"mesh {m['name']} {m['triangles']} {m['edges']}" for m in info["meshes"]]
expected += [f"light {l['name']} {l['radius']:.6g}" for l in info["lights"]]
got = open(sys.argv[2]).read().split("\n")[:-1]
if got != expected or not info["meshes"]:
    sys.exit(f"the consumer read {got}, meshprep info says {expected}")
print(f"the installed package read {len(info['meshes'])} meshes and {len(info['lights'])} lights")
PY
# The same scene with its tables stored (version 3) reads the same; with one edge's
# forward flag flipped in the stored table, which the reader takes as it is, the consumer's
# own rules must catch it (exit 3, naming the rule).
"$work/prefix/bin/meshprep" build "$source_dir/data/scenes/courtyard.gltf" -o "$work/stored.glb" \
  --stored-shadow-meshes -q
"$work/consumer-build/read_asset" "$work/stored.glb" >"$work/stored.txt"
diff "$work/read.txt" "$work/stored.txt" >/dev/null || { echo "version 3 reads differently"; exit 1; }
python3 - "$work/stored.glb" "$work/flipped.glb" <<'PY'
import json, struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
json_length = struct.unpack_from("<I", data, 12)[0]
document = json.loads(data[20:20 + json_length])
view = document["bufferViews"][document["extensions"]["WEDGE_shadow_asset"]["meshes"][0]["edges"]]
at = 20 + json_length + 8 + view.get("byteOffset", 0) + 16  # edge 0's forward word
struct.pack_into("<I", data, at, struct.unpack_from("<I", data, at)[0] ^ 1)
open(sys.argv[2], "wb").write(data)
PY
status=0
"$work/consumer-build/read_asset" "$work/flipped.glb" 2>"$work/flipped.txt" >/dev/null || status=$?
[ "$status" = 3 ] && grep -q "forward flag" "$work/flipped.txt" ||
  { echo "flipped forward flag: exit $status: $(cat "$work/flipped.txt")"; exit 1; }
status=0
"$work/consumer-build/read_asset" "$work/missing.glb" 2>"$work/missing.txt" || status=$?
[ "$status" = 2 ] && grep -q missing.glb "$work/missing.txt" || { echo "missing file: exit $status"; exit 1; }
