# Every test is registered through wedge_add_test (cmake/WedgeTests.cmake), which gives it
# its labels: unit, gl, e2e, testdata, validator, blender, glslang, docs.

wedge_add_test(lutgen_coverage_test SOURCES lutgen_coverage_test.cpp LIBS wedge_lutgen UNIT)
wedge_add_test(lutgen_tables_test SOURCES lutgen_tables_test.cpp LIBS wedge_lutgen UNIT)
wedge_add_test(lutgen_sector_triangle_test SOURCES lutgen_sector_triangle_test.cpp
  LIBS wedge_lutgen USES data UNIT)
wedge_add_test(lutgen_planar_test SOURCES lutgen_planar_test.cpp LIBS wedge_lutgen USES data UNIT)
wedge_add_test(lutgen_union_test SOURCES lutgen_union_test.cpp LIBS wedge_lutgen USES data UNIT)
wedge_add_test(lutgen_fused_test SOURCES lutgen_fused_test.cpp LIBS wedge_lutgen USES data UNIT)
wedge_add_test(lutgen_compare_test SOURCES lutgen_compare_test.cpp LIBS wedge_lutgen USES data UNIT)
wedge_add_test(lutgen_stability_test SOURCES lutgen_stability_test.cpp LIBS wedge_lutgen UNIT)
wedge_add_test(lutgen_tables_doc_test SOURCES lutgen_tables_doc_test.cpp
  LIBS wedge_lutgen nlohmann_json::nlohmann_json USES docs)
wedge_add_test(lutgen_fit_for_asset_test SOURCES lutgen_fit_for_asset_test.cpp
  LIBS wedge_meshprep wedge_lutgen USES data UNIT)
wedge_add_test(formats_test SOURCES formats_test.cpp LIBS wedge_lutgen PkgConfig::PNG USES data UNIT)
wedge_add_test(formats_gltf_test SOURCES formats_gltf_test.cpp LIBS wedge_meshprep USES data UNIT)
wedge_add_test(formats_obj_test SOURCES formats_obj_test.cpp LIBS wedge_meshprep
  USES data testdata)
wedge_add_test(cli_main_test SOURCES cli_main_test.cpp LIBS wedge_core CLI11::CLI11 UNIT)
wedge_add_test(cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json TOOLS lutgen
  USES data)

wedge_add_test(meshprep_adjacency_test SOURCES meshprep_adjacency_test.cpp
  LIBS wedge_meshprep OpenMeshCore UNIT)
wedge_add_test(meshprep_silhouette_test SOURCES meshprep_silhouette_test.cpp LIBS wedge_meshprep
  USES data UNIT)
wedge_add_test(meshprep_tree_test SOURCES meshprep_tree_test.cpp LIBS wedge_meshprep UNIT)
wedge_add_test(meshprep_repair_test SOURCES meshprep_repair_test.cpp LIBS wedge_meshprep UNIT)
wedge_add_test(meshprep_orientation_test SOURCES meshprep_orientation_test.cpp
  LIBS wedge_meshprep UNIT)
# CGAL's AABB tree measures the shadow proxies' distances from their render surfaces.
wedge_add_test(meshprep_shadow_lod_test SOURCES meshprep_shadow_lod_test.cpp
  LIBS wedge_meshprep CGAL::CGAL UNIT)
wedge_add_test(meshprep_self_shadow_test SOURCES meshprep_self_shadow_test.cpp
  LIBS wedge_meshprep UNIT)
wedge_add_test(meshprep_asset_test SOURCES meshprep_asset_test.cpp LIBS wedge_meshprep OpenMeshCore
  USES data validator)
wedge_add_test(meshprep_planar_light_test SOURCES meshprep_planar_light_test.cpp
  LIBS wedge_meshprep USES data validator)
wedge_add_test(meshprep_cli_test SOURCES meshprep_cli_test.cpp LIBS wedge_meshprep TOOLS meshprep
  USES data)
wedge_add_test(meshprep_cache_test SOURCES meshprep_cache_test.cpp LIBS wedge_meshprep
  TOOLS meshprep USES data)
wedge_add_test(meshprep_plan_test SOURCES meshprep_plan_test.cpp LIBS wedge_meshprep TOOLS meshprep
  USES data blender)
wedge_add_test(meshprep_e2e_test SOURCES meshprep_e2e_test.cpp LIBS wedge_meshprep TOOLS meshprep
  USES testdata validator)
wedge_add_test(meshprep_blender_test SOURCES meshprep_blender_test.cpp LIBS wedge_meshprep
  TOOLS meshprep USES blender)

add_subdirectory(fuzz)

# Each room includes only the rooms docs/architecture.md says it depends on, and no other
# room's detail/ headers.
wedge_add_test(IncludeLayeringFollowsTheArchitecture UNIT
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layering.py ${PROJECT_SOURCE_DIR})

# The installed CMake package builds a project outside the tree that reads an asset, with
# this build's compiler (and, in the sanitizer build, its sanitizers, which the installed
# static libraries need at link time).
if(WEDGE_FUZZ)
  set(WEDGE_CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()
wedge_add_test(InstalledPackageReadsAnAsset TOOLS meshprep
  COMMAND sh -c "$<TARGET_FILE:meshprep> build '${PROJECT_SOURCE_DIR}/data/scenes/courtyard.gltf' -o install_asset -q && '${CMAKE_CURRENT_SOURCE_DIR}/tools/install_consumer.sh' '${PROJECT_SOURCE_DIR}' '${PROJECT_BINARY_DIR}' install_work install_asset/courtyard.glb '${CMAKE_CXX_COMPILER}' '${WEDGE_CONSUMER_FLAGS}'")

if(NOT WEDGE_BUILD_VIEWER)
  return()
endif()

wedge_add_test(viewer_test SOURCES viewer_test.cpp LIBS wedge_viewer USES data GL)
wedge_add_test(viewer_light_outline_test SOURCES viewer_light_outline_test.cpp LIBS wedge_viewer
  UNIT)
wedge_add_test(viewer_planar_test SOURCES viewer_planar_test.cpp LIBS wedge_viewer USES data GL)

# The GPU-against-C++ math test: a compute shader runs the viewer's GLSL math on llvmpipe.
wedge_embed_shaders(wedge_test_shaders NAME test_shaders STAGES shaders/math_probe.comp.glsl
  INCLUDE ${PROJECT_SOURCE_DIR}/viewer/shaders ${PROJECT_BINARY_DIR}/viewer/viewer_shaders/include
  DEPENDS ${PROJECT_SOURCE_DIR}/viewer/shaders/interface.def)
add_dependencies(wedge_test_shaders wedge_viewer_shaders)
wedge_add_test(viewer_shader_math_test SOURCES viewer_shader_math_test.cpp
  LIBS wedge_viewer wedge_test_shaders GL)

wedge_add_test(viewer_wedges_test SOURCES viewer_wedges_test.cpp LIBS wedge_viewer UNIT)
wedge_add_test(viewer_difference_test SOURCES viewer_difference_test.cpp LIBS wedge_viewer UNIT)
wedge_add_test(viewer_bench_report_test SOURCES viewer_bench_report_test.cpp LIBS wedge_viewer
  UNIT)
wedge_add_test(viewer_stability_test SOURCES viewer_stability_test.cpp LIBS wedge_viewer
  USES data GL)
wedge_add_test(viewer_shadow_lod_test SOURCES viewer_shadow_lod_test.cpp LIBS wedge_viewer
  USES testdata GL)
wedge_add_test(viewer_real_models_test SOURCES viewer_real_models_test.cpp LIBS wedge_viewer
  USES testdata GL)
wedge_add_test(viewer_architecture_test SOURCES viewer_architecture_test.cpp LIBS wedge_viewer
  USES testdata GL)
wedge_add_test(viewer_fused_test SOURCES viewer_fused_test.cpp LIBS wedge_viewer
  USES data testdata GL)
wedge_add_test(viewer_cli_test SOURCES viewer_cli_test.cpp
  LIBS wedge_formats nlohmann_json::nlohmann_json TOOLS meshprep wedgeview lutgen USES data GL)
wedge_add_test(cli_conventions_test SOURCES cli_conventions_test.cpp
  LIBS nlohmann_json::nlohmann_json TOOLS meshprep wedgeview lutgen USES data
  DEFINES WEDGE_VERSION="${WEDGE_VERSION}")

# The window test: a real GLFW window under Xvfb, read back after three frames, must show
# exactly the frame that the headless EGL path renders.
wedge_add_test(WedgeviewWindowUnderXvfbShowsTheHeadlessFrame TOOLS meshprep wedgeview GL
  COMMAND sh -c "$<TARGET_FILE:meshprep> build '${PROJECT_SOURCE_DIR}/data/scenes/courtyard.gltf' -o window_test > /dev/null && xvfb-run -a -s '-screen 0 640x480x24' $<TARGET_FILE:wedgeview> window_test/courtyard.glb --size 160x120 --window-frames 3 --screenshot window_test/window.png && $<TARGET_FILE:wedgeview> --headless window_test/courtyard.glb --size 160x120 --screenshot window_test/headless.png > /dev/null && cmp window_test/window.png window_test/headless.png")

# Every example of the READMEs runs as written and prints what the README shows; and the
# check fails on a README whose shown output is stale.
wedge_add_test(ReadmeExamplesRunAsWritten TOOLS lutgen meshprep wedgeview
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/readme_examples.py --check
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme_examples)
wedge_add_test(ReadmeCheckFailsOnAStaleOutput TOOLS lutgen
  COMMAND sh -c "rm -rf stale_readme && mkdir -p stale_readme && ln -s '${PROJECT_SOURCE_DIR}/data' stale_readme/data && printf '%s\\n' '```sh' 'meshprep build missing.obj -o x   # exit 2' '$ lutgen --version' 'wedgebake lutgen 0.0.0' '```' > stale_readme/README.md && ! python3 '${CMAKE_CURRENT_SOURCE_DIR}/tools/readme_examples.py' --check stale_readme '${PROJECT_BINARY_DIR}' stale_readme_work > stale_readme/log && grep -q 'lutgen --version' stale_readme/log && grep -q '1 of 2 README examples' stale_readme/log && rm -rf stale_readme stale_readme_work")
