#!/bin/sh
# Fetches real models this project did not make, for the end-to-end tests: meshes from
# Debian's libcgal-demo data set (several with holes, open borders, inconsistent
# orientation or degenerate faces), then derived files made by independent tools:
# a glTF by Debian's gltfpack, a .drc by draco_encoder, a KHR_draco_mesh_compression
# glTF by draco_transcoder; models of Debian's assimp-testmodels and its IFC building
# converted by assimp; and scan scenes (scan_scene.py): the dense 52k-triangle
# armadillo, the shadow-LOD blob and dragon. Usage: make_testdata.sh OUTDIR (make runs it when these scripts change)
set -eu
mkdir -p "$(dirname "$1")"
out="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$out.tmp" && mkdir -p "$out.tmp" && cd "$out.tmp"
# Package lists may be missing or stale on a machine where `make deps` had nothing to install.
sudo=""
[ "$(id -u)" = 0 ] || sudo=sudo
apt-get download libcgal-demo >download.log 2>&1 ||
  { $sudo apt-get update -qq && apt-get download libcgal-demo >download.log 2>&1; } ||
  { cat download.log; exit 1; }
dpkg-deb -x libcgal-demo_*.deb deb
meshes="cube.off elephant.off knot1.off blobby.off sphere.ply sphere.stl couplingdown.off
  elephant-with-holes.off mesh_with_border.off blobby_3cc.off cube-ouvert.off open_cube.off fold.off
  tet-shuffled.off mech-holes-shark.off quads_to_stitch.off pig.stl
  degtri_sliding.off tetra_intersected_by_triangle.off armadillo.off lion.off ChineseDragon-10kv.off"
members=""
for m in $meshes; do members="$members data/meshes/$m"; done
tar xzf deb/usr/share/doc/libcgal-dev/data.tar.gz $members
mkdir -p meshes derived
mv data/meshes/* meshes/
python3 "$here/off_to_obj.py" meshes/elephant.off derived/elephant.obj
python3 "$here/off_to_obj.py" meshes/mech-holes-shark.off derived/shark.obj
gltfpack -i derived/elephant.obj -o derived/elephant_gltfpack.glb >/dev/null
gltfpack -noq -i derived/shark.obj -o derived/shark_gltfpack.glb >/dev/null
draco_encoder -i derived/elephant.obj -o derived/elephant.drc -qp 16 >/dev/null
draco_transcoder -i derived/shark_gltfpack.glb -o derived/shark_draco.glb >/dev/null
python3 "$here/scan_scene.py" meshes/armadillo.off derived/dense_scan.gltf
# The shadow-LOD screen target: a wide blob and a coiled dragon under a 0.5 m light.
python3 "$here/scan_scene.py" meshes/blobby.off derived/blobby_scan.gltf --light-radius 0.5
python3 "$here/scan_scene.py" meshes/ChineseDragon-10kv.off derived/dragon_scan.gltf --light-radius 0.5
# Real models from Debian's assimp-testmodels in every format meshprep reads (the ones an
# outside run found wedge-fused refusing among them), and its IFC building AC14-FZK-Haus
# converted to glTF 2.0 by assimp's own command-line tool: real architectural CAD.
apt-get download assimp-testmodels >>download.log 2>&1 || { cat download.log; exit 1; }
dpkg-deb -x assimp-testmodels_*.deb assimp-deb
models=assimp-deb/usr/share/assimp/models
mkdir -p assimp
for m in OBJ/WusonOBJ.obj OBJ/concave_polygon.obj OBJ/regr01.obj OBJ/spider.obj PLY/Wuson.ply \
  PLY/cube_binary.ply OFF/Wuson.off STL/sphereWithHole.stl STL/Spider_binary.stl STL/Wuson.stl \
  glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb; do
  cp "$models/$m" assimp/
done
assimp export "$models/IFC/AC14-FZK-Haus.ifc" derived/fzk_haus.glb -fglb2 >/dev/null
# The engine compressed with KHR_draco_mesh_compression, to build as its source does.
draco_transcoder -i assimp/2CylinderEngine.glb -o derived/2CylinderEngine_draco.glb >/dev/null
rm -rf deb data libcgal-demo_*.deb assimp-deb assimp-testmodels_*.deb download.log
cd / && rm -rf "$out" && mv "$out.tmp" "$out" && touch "$out/.ready"
