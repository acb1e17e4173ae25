#!/bin/sh
# The demo: every table kind baked and verified, the methods compared on the bundled
# scenes, assets built and drawn by each shadow method against the Embree reference,
# the speed-against-accuracy bench, and shadow LOD on a real scan. `make demo` runs it
# after the build; every output lands in OUT_DIR.
#
# Usage: demo/run.sh BUILD_DIR OUT_DIR [all|lod]
#   all (default)  every part below, in order
#   lod            the shadow-LOD part alone (`make demo-lod`)
set -eu

build=${1:?usage: demo/run.sh BUILD_DIR OUT_DIR [all|lod]}
out=${2:?usage: demo/run.sh BUILD_DIR OUT_DIR [all|lod]}
part=${3:-all}
lutgen=$build/lutgen/lutgen
meshprep=$build/meshprep/meshprep
wedgeview=$build/viewer/wedgeview
view=$out/view
assets=$out/assets

# Coverage tables: the thesis's two sphere tables, the 4D tables for disk, rectangle
# and textured lights, and the atan2 cube map; each verified against its closed form.
tables() {
  $lutgen bake sphere3d --param thesis -n 32 -o "$out/sphere3d_thesis_32.exr"
  $lutgen bake sphere3d --param angle-sorted -n 32 -o "$out/sphere3d_angle-sorted_32.exr"
  $lutgen bake ama4d --light disk --param endpoints -n 32 -o "$out/ama4d_disk_32.exr"
  $lutgen bake ama4d --light disk -n 8 -o "$out/ama4d_sector-triangle_disk_8.exr"
  $lutgen bake ama4d --light rect -n 8 -o "$out/ama4d_sector-triangle_rect_8.exr"
  cp data/textures/softbox.png "$out/softbox.png"
  $lutgen bake ama4d --light textured --texture "$out/softbox.png" --param endpoints -n 32 \
    -o "$out/ama4d_textured_32.exr"
  $lutgen bake ama4d --light textured --texture "$out/softbox.png" -n 30 \
    -o "$out/ama4d_sector-triangle_textured_30.exr"
  $lutgen bake atan2cube -n 64 -o "$out/atan2cube_64.exr"
  $lutgen verify "$out/sphere3d_angle-sorted_32.exr" --json "$out/verify_angle-sorted_32.json"
  $lutgen verify "$out/sphere3d_thesis_32.exr" --json "$out/verify_thesis_32.json"
  $lutgen verify "$out/ama4d_textured_32.exr" --json "$out/verify_ama4d_textured_32.json"
  $lutgen verify "$out/ama4d_sector-triangle_textured_30.exr" --max-error 0.00390625 \
    --json "$out/verify_ama4d_sector-triangle_textured_30.json"
  $lutgen verify "$out/atan2cube_64.exr" --json "$out/verify_atan2cube_64.json"
  # The smallest tables that meet 0.002 for the softbox texture.
  $lutgen fit --max-error 0.002 --texture "$out/softbox.png" -o "$out/fit" --json "$out/fit.json"
}

# The CPU comparison of coverage methods on lutgen's analytic scenes, and its charts.
compare() {
  $lutgen compare data/scenes/square_h2_r0.5.json --table "$out/sphere3d_thesis_32.exr" \
    --table "$out/sphere3d_angle-sorted_32.exr" --table "$out/ama4d_disk_32.exr" \
    --table "$out/ama4d_sector-triangle_disk_8.exr" \
    --csv "$out/compare_square.csv" --json "$out/compare_square.json"
  $lutgen compare data/scenes/two_squares.json --csv "$out/compare_two_squares.csv" \
    --json "$out/compare_two_squares.json"
  $lutgen compare data/scenes/l_prism_mesh.json --csv "$out/compare_l_prism.csv" \
    --json "$out/compare_l_prism.json"
  $lutgen compare data/scenes/softbox_square.json --table "$out/ama4d_sector-triangle_textured_30.exr" \
    --table "$out/ama4d_textured_32.exr" --max-error 0.01 \
    --csv "$out/compare_softbox_square.csv" --json "$out/compare_softbox_square.json"
  $lutgen chart --texture "$out/softbox.png" -o "$out/charts"
}

# One wedgeview frame of ASSET with METHOD, compared with REFERENCE_VIS, into NAME.png,
# NAME_vs_reference.png and NAME.json; extra flags follow.
frame() {
  frame_asset=$1 frame_method=$2 frame_reference=$3 frame_name=$4
  shift 4
  $wedgeview --headless "$frame_asset" --method "$frame_method" --size 480x360 \
    --screenshot "$view/$frame_name.png" --compare-to "$frame_reference" \
    --difference "$view/${frame_name}_vs_reference.png" --json "$view/$frame_name.json" "$@"
}

# The courtyard: its asset built and checked, the reference, and the methods against it.
courtyard() {
  $meshprep build data/scenes/courtyard.gltf -o "$assets" --json "$assets/courtyard.json"
  $meshprep check "$assets/courtyard.glb"
  $wedgeview --headless "$assets/courtyard.glb" --method reference --samples 256 --size 480x360 \
    --dump-visibility "$view/reference_vis.exr" --screenshot "$view/reference.png" \
    --json "$view/reference.json"
  frame "$assets/courtyard.glb" hard "$view/reference_vis.exr" hard --frames 20 \
    --dump-visibility "$view/hard_vis.exr" --dump-position "$view/position.exr"
  frame "$assets/courtyard.glb" wedge-batched "$view/reference_vis.exr" wedge-batched --frames 20 \
    --dump-visibility "$view/wedge-batched_vis.exr"
  $wedgeview --headless "$assets/courtyard.glb" --method wedge-loop --size 480x360 --frames 20 \
    --screenshot "$view/wedge-loop.png" --compare-to "$view/reference_vis.exr" \
    --json "$view/wedge-loop.json"
}

# The courtyard under a textured softbox, with the default tables and with tables that
# `lutgen fit --for` sized for the asset.
softbox() {
  asset=$assets/courtyard_softbox.glb
  $meshprep build data/scenes/courtyard_softbox.gltf -o "$assets" \
    --json "$assets/courtyard_softbox.json"
  $wedgeview --headless "$asset" --method reference --samples 256 --size 480x360 \
    --dump-visibility "$view/softbox_reference_vis.exr" --screenshot "$view/softbox_reference.png"
  frame "$asset" wedge-batched "$view/softbox_reference_vis.exr" softbox_wedge-batched --frames 20 \
    --dump-visibility "$view/softbox_wedge-batched_vis.exr"
  $lutgen fit --for "$asset" --max-error 0.004 -o "$out/softbox_tables" \
    --json "$out/softbox_tables.json"
  $wedgeview --headless "$asset" --method wedge-batched --size 480x360 --frames 5 \
    --tables "$out/softbox_tables" --screenshot "$view/softbox_fitted_tables.png" \
    --compare-to "$view/softbox_reference_vis.exr" --json "$view/softbox_fitted_tables.json"
}

# wedgeview bench: every method against the truth, error against frame time, with the
# growth chart; then wedge-fused's frame of the courtyard.
bench() {
  $meshprep build data/scenes/growth.gltf -o "$assets"
  $wedgeview bench "$assets/courtyard.glb" -o "$view/bench" --tables "$out" \
    --growth "$assets/growth.glb" --planar-texture data/textures/softbox.png \
    --json "$view/bench/bench.json"
  frame "$assets/courtyard.glb" wedge-fused "$view/reference_vis.exr" wedge-fused --frames 20
}

# The colonnade, where penumbrae of many pillars overlap: wedge-batched and wedge-fused
# against a 1024-ray reference, and its own bench.
colonnade() {
  $meshprep build data/scenes/colonnade.gltf -o "$assets"
  $wedgeview --headless "$assets/colonnade.glb" --method reference --samples 1024 --size 480x360 \
    --dump-visibility "$view/colonnade_reference_vis.exr" --screenshot "$view/colonnade_reference.png"
  for method in wedge-batched wedge-fused; do
    frame "$assets/colonnade.glb" $method "$view/colonnade_reference_vis.exr" \
      "colonnade_$method" --frames 5
  done
  $wedgeview bench "$assets/colonnade.glb" -o "$view/bench_colonnade" --size 240x180 \
    --frames 5 --truth-samples 2048 --json "$view/bench_colonnade/bench.json"
}

# Shadow LOD (docs/shadow-lod.md): the libcgal-demo dragon on a floor under a 0.5 m
# light, built with --shadow-lod off and auto, each drawn by wedge-batched against one
# Embree reference (a proxy's render mesh is the full one, so one truth serves both),
# and auto against off. dragon_auto_own_error.png is the proxies' own error: the
# reference traced with them (--trace shadow) against the truth, apart from any method's.
# Each JSON gives its wedges and screen RMS.
lod() {
  lod_out=$out/shadow_lod
  camera="--size 480x360 --camera 1.5,2.6,3.4,-0.7,0.5,-0.6"
  mkdir -p "$lod_out"
  for setting in off auto; do
    $meshprep build "$build/testdata/derived/dragon_scan.gltf" -o "$lod_out/dragon_$setting.glb" \
      --shadow-lod $setting --json "$lod_out/dragon_$setting.build.json" -q
  done
  # shellcheck disable=SC2086 # $camera is a list of flags
  $wedgeview --headless "$lod_out/dragon_off.glb" --method reference --samples 256 $camera \
    --dump-visibility "$lod_out/reference_vis.exr" --screenshot "$lod_out/reference.png"
  for setting in off auto; do
    # shellcheck disable=SC2086
    $wedgeview --headless "$lod_out/dragon_$setting.glb" --method wedge-batched $camera --frames 5 \
      --screenshot "$lod_out/dragon_$setting.png" --compare-to "$lod_out/reference_vis.exr" \
      --difference "$lod_out/dragon_${setting}_vs_reference.png" \
      --dump-visibility "$lod_out/dragon_${setting}_vis.exr" --json "$lod_out/dragon_$setting.json"
  done
  # shellcheck disable=SC2086
  $wedgeview --headless "$lod_out/dragon_auto.glb" --method wedge-batched $camera --frames 1 \
    --compare-to "$lod_out/dragon_off_vis.exr" --difference "$lod_out/dragon_auto_vs_off.png" \
    --json "$lod_out/dragon_auto_vs_off.json"
  # shellcheck disable=SC2086
  $wedgeview --headless "$lod_out/dragon_auto.glb" --method reference --samples 256 \
    --trace shadow $camera --compare-to "$lod_out/reference_vis.exr" \
    --difference "$lod_out/dragon_auto_own_error.png" --json "$lod_out/dragon_auto_own_error.json"
}

mkdir -p "$out"
case $part in
  all) tables; compare; courtyard; softbox; bench; colonnade; lod ;;
  lod) lod ;;
  *) echo "demo/run.sh: unknown part '$part' (all or lod)" >&2; exit 1 ;;
esac
echo "wedgebake: demo outputs are in $out/"
