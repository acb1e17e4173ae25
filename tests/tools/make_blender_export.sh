#!/bin/sh
# Installs Blender from Debian (with the numpy its glTF exporter imports) when it is
# missing, then exports tests/tools/blender_scene.py's scene with Blender's stock glTF
# exporter into OUTDIR/blender_scene.glb, and tests/tools/blender_addon_scene.py's with the
# exporter and wedgebake's add-on (integrations/blender) into OUTDIR/blender_addon_scene.glb.
# Usage: make_blender_export.sh OUTDIR
set -eu
mkdir -p "$1"
out="$(cd "$1" && pwd)"
here="$(cd "$(dirname "$0")" && pwd)"
addon="$here/../../integrations/blender/wedgebake_gltf.py"
newer_than_sources() {
  for source in "$here/blender_scene.py" "$here/blender_addon_scene.py" "$addon" "$0"; do
    [ "$1" -nt "$source" ] || return 1
  done
}
[ -f "$out/blender_scene.glb" ] && newer_than_sources "$out/blender_scene.glb" && exit 0
sudo=""
[ "$(id -u)" = 0 ] || sudo=sudo
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
if ! installed blender || ! installed python3-numpy; then
  echo "wedgebake: installing Blender from Debian for the export test"
  { $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends blender python3-numpy >/dev/null 2>&1 ||
    { $sudo apt-get update -qq && $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
        --no-install-recommends blender python3-numpy >/dev/null; }; }
fi
rm -f "$out/blender_scene.tmp.glb" "$out/blender_addon_scene.glb"
blender -b --factory-startup --python-exit-code 1 --python "$here/blender_scene.py" -- \
  "$out/blender_scene.tmp.glb" >"$out/blender_export.log" 2>&1 ||
  { cat "$out/blender_export.log"; exit 1; }
# The add-on installed as a user would, in a user scripts folder of its own.
mkdir -p "$out/scripts/addons"
cp "$addon" "$out/scripts/addons/"
BLENDER_USER_SCRIPTS="$out/scripts" blender -b --factory-startup --python-exit-code 1 \
  --python "$here/blender_addon_scene.py" -- "$out/blender_addon_scene.glb" \
  >"$out/blender_addon_export.log" 2>&1 || { cat "$out/blender_addon_export.log"; exit 1; }
# The Softbox light's texture, which must lie beside the export.
cp "$here/../../data/textures/softbox.png" "$out/softbox.png"
mv "$out/blender_scene.tmp.glb" "$out/blender_scene.glb"
