#!/bin/sh
# Installs wedgebake from BUILD into a scratch prefix, builds tests/consumer against the
# installed CMake package alone (no path into the source or build tree), and reads ASSET
# with it: the consumer's GoogleTest suite (tests/consumer/installed_reader_test.cpp)
# asserts the asset format's rules on ASSET and on the same scene stored as version 3, that
# a stored table broken on purpose breaks its rule, that the meshes and lights match
# `meshprep info --json`, and that a missing file is a bad-input error naming it. The three
# tools must be installed and run, and no private header installed.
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
# The assets the consumer's tests read: ASSET, its `meshprep info`, the same scene with its
# tables stored (version 3), and that with edge 0's forward flag of mesh 0 flipped.
"$work/prefix/bin/meshprep" info "$asset" --json "$work/info.json" >/dev/null
"$work/prefix/bin/meshprep" build "$source_dir/data/scenes/courtyard.gltf" -o "$work/stored.glb" \
  --stored-shadow-meshes -q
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
"$work/consumer-build/installed_reader_test" "$asset" "$work/stored.glb" "$work/flipped.glb" \
  "$work/info.json"
