# Every test links the shared fixtures library (tests/fixtures).
link_libraries(wedge_test_fixtures)

include(GoogleTest)
function(wedge_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wedge_lutgen GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

wedge_test(lutgen_coverage_test lutgen_coverage_test.cpp)
wedge_test(lutgen_tables_test lutgen_tables_test.cpp)
wedge_test(lutgen_sector_triangle_test lutgen_sector_triangle_test.cpp)
wedge_test(lutgen_planar_test lutgen_planar_test.cpp)
wedge_test(lutgen_union_test lutgen_union_test.cpp)
wedge_test(lutgen_fused_test lutgen_fused_test.cpp)
target_compile_definitions(lutgen_fused_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_compile_definitions(lutgen_union_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_compile_definitions(lutgen_planar_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_compile_definitions(lutgen_sector_triangle_test PRIVATE
  WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
wedge_test(formats_test formats_test.cpp)
target_compile_definitions(formats_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(formats_test PRIVATE PkgConfig::PNG)
wedge_test(lutgen_compare_test lutgen_compare_test.cpp)
target_compile_definitions(lutgen_compare_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
wedge_test(lutgen_stability_test lutgen_stability_test.cpp)

add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE WEDGE_LUTGEN_PATH="$<TARGET_FILE:lutgen>"
  WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_dependencies(cli_test lutgen)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)

function(wedge_meshprep_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wedge_meshprep GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
wedge_meshprep_test(lutgen_fit_for_asset_test lutgen_fit_for_asset_test.cpp)
target_link_libraries(lutgen_fit_for_asset_test PRIVATE wedge_lutgen)
wedge_meshprep_test(meshprep_adjacency_test meshprep_adjacency_test.cpp)
target_link_libraries(meshprep_adjacency_test PRIVATE OpenMeshCore)
wedge_meshprep_test(meshprep_silhouette_test meshprep_silhouette_test.cpp)
wedge_meshprep_test(meshprep_tree_test meshprep_tree_test.cpp)
wedge_meshprep_test(meshprep_repair_test meshprep_repair_test.cpp)
wedge_meshprep_test(meshprep_orientation_test meshprep_orientation_test.cpp)
# CGAL's AABB tree measures the shadow proxies' distances from their render surfaces.
wedge_meshprep_test(meshprep_shadow_lod_test meshprep_shadow_lod_test.cpp)
target_link_libraries(meshprep_shadow_lod_test PRIVATE CGAL::CGAL)
wedge_meshprep_test(meshprep_self_shadow_test meshprep_self_shadow_test.cpp)
wedge_meshprep_test(formats_gltf_test formats_gltf_test.cpp)
wedge_meshprep_test(meshprep_asset_test meshprep_asset_test.cpp)
target_link_libraries(meshprep_asset_test PRIVATE OpenMeshCore)
target_compile_definitions(meshprep_asset_test PRIVATE WEDGE_NODE_MODULES="${PROJECT_BINARY_DIR}/npm/node_modules"
  WEDGE_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools")
wedge_meshprep_test(meshprep_planar_light_test meshprep_planar_light_test.cpp)
target_compile_definitions(meshprep_planar_light_test PRIVATE
  WEDGE_NODE_MODULES="${PROJECT_BINARY_DIR}/npm/node_modules" WEDGE_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools")
wedge_meshprep_test(meshprep_cli_test meshprep_cli_test.cpp)
target_compile_definitions(meshprep_cli_test PRIVATE WEDGE_MESHPREP_PATH="$<TARGET_FILE:meshprep>")
add_dependencies(meshprep_cli_test meshprep)
wedge_meshprep_test(meshprep_cache_test meshprep_cache_test.cpp)
target_compile_definitions(meshprep_cache_test PRIVATE WEDGE_MESHPREP_PATH="$<TARGET_FILE:meshprep>")
add_dependencies(meshprep_cache_test meshprep)
wedge_meshprep_test(meshprep_plan_test meshprep_plan_test.cpp)
target_compile_definitions(meshprep_plan_test PRIVATE WEDGE_MESHPREP_PATH="$<TARGET_FILE:meshprep>"
  WEDGE_BLENDER_EXPORT_DIR="${PROJECT_BINARY_DIR}/testdata-blender")
add_dependencies(meshprep_plan_test meshprep)
wedge_meshprep_test(meshprep_e2e_test meshprep_e2e_test.cpp)
target_compile_definitions(meshprep_e2e_test PRIVATE WEDGE_MESHPREP_PATH="$<TARGET_FILE:meshprep>"
  WEDGE_TESTDATA_DIR="${PROJECT_BINARY_DIR}/testdata" WEDGE_NODE_MODULES="${PROJECT_BINARY_DIR}/npm/node_modules"
  WEDGE_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools")
add_dependencies(meshprep_e2e_test meshprep)

add_subdirectory(fuzz)

add_executable(viewer_test viewer_test.cpp)
target_link_libraries(viewer_test PRIVATE wedge_viewer GTest::gtest_main)
target_include_directories(viewer_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(viewer_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(viewer_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

add_executable(viewer_light_outline_test viewer_light_outline_test.cpp)
target_link_libraries(viewer_light_outline_test PRIVATE wedge_viewer GTest::gtest_main)
target_include_directories(viewer_light_outline_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(viewer_light_outline_test DISCOVERY_TIMEOUT 60)

add_executable(viewer_planar_test viewer_planar_test.cpp)
target_link_libraries(viewer_planar_test PRIVATE wedge_viewer GTest::gtest_main)
target_include_directories(viewer_planar_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(viewer_planar_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(viewer_planar_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

# The GPU-against-C++ math test: a compute shader runs the viewer's GLSL math on llvmpipe.
wedge_embed_shaders(wedge_test_shaders NAME test_shaders STAGES shaders/math_probe.comp.glsl
  INCLUDE ${PROJECT_SOURCE_DIR}/viewer/shaders ${PROJECT_BINARY_DIR}/viewer/viewer_shaders/include
  DEPENDS ${PROJECT_SOURCE_DIR}/viewer/shaders/interface.def)
add_dependencies(wedge_test_shaders wedge_viewer_shaders)
add_executable(viewer_shader_math_test viewer_shader_math_test.cpp)
target_link_libraries(viewer_shader_math_test PRIVATE wedge_viewer wedge_test_shaders GTest::gtest_main)
target_include_directories(viewer_shader_math_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(viewer_shader_math_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

add_executable(viewer_wedges_test viewer_wedges_test.cpp)
target_link_libraries(viewer_wedges_test PRIVATE wedge_viewer GTest::gtest_main)
target_include_directories(viewer_wedges_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(viewer_wedges_test DISCOVERY_TIMEOUT 60)

add_executable(viewer_difference_test viewer_difference_test.cpp)
target_link_libraries(viewer_difference_test PRIVATE wedge_viewer GTest::gtest_main)
gtest_discover_tests(viewer_difference_test DISCOVERY_TIMEOUT 60)

add_executable(viewer_cli_test viewer_cli_test.cpp)
target_link_libraries(viewer_cli_test PRIVATE wedge_formats GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(viewer_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(viewer_cli_test PRIVATE WEDGE_MESHPREP_PATH="$<TARGET_FILE:meshprep>"
  WEDGE_WEDGEVIEW_PATH="$<TARGET_FILE:wedgeview>" WEDGE_LUTGEN_PATH="$<TARGET_FILE:lutgen>"
  WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_dependencies(viewer_cli_test meshprep wedgeview lutgen)
gtest_discover_tests(viewer_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

# The window test: a real GLFW window under Xvfb, read back after three frames, must show
# exactly the frame that the headless EGL path renders.
add_test(NAME WedgeviewWindowUnderXvfbShowsTheHeadlessFrame
  COMMAND sh -c "$<TARGET_FILE:meshprep> build '${PROJECT_SOURCE_DIR}/data/scenes/courtyard.gltf' -o window_test > /dev/null && xvfb-run -a -s '-screen 0 640x480x24' $<TARGET_FILE:wedgeview> window_test/courtyard.glb --size 160x120 --window-frames 3 --screenshot window_test/window.png && $<TARGET_FILE:wedgeview> --headless window_test/courtyard.glb --size 160x120 --screenshot window_test/headless.png > /dev/null && cmp window_test/window.png window_test/headless.png"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(WedgeviewWindowUnderXvfbShowsTheHeadlessFrame PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

add_executable(viewer_stability_test viewer_stability_test.cpp)
target_link_libraries(viewer_stability_test PRIVATE wedge_viewer GTest::gtest_main)
target_compile_definitions(viewer_stability_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(viewer_stability_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

add_executable(viewer_shadow_lod_test viewer_shadow_lod_test.cpp)
target_link_libraries(viewer_shadow_lod_test PRIVATE wedge_viewer GTest::gtest_main)
target_compile_definitions(viewer_shadow_lod_test PRIVATE
  WEDGE_TESTDATA_DIR="${PROJECT_BINARY_DIR}/testdata")
gtest_discover_tests(viewer_shadow_lod_test DISCOVERY_TIMEOUT 60)

add_executable(viewer_real_models_test viewer_real_models_test.cpp)
target_link_libraries(viewer_real_models_test PRIVATE wedge_viewer GTest::gtest_main)
target_compile_definitions(viewer_real_models_test PRIVATE
  WEDGE_TESTDATA_DIR="${PROJECT_BINARY_DIR}/testdata")
gtest_discover_tests(viewer_real_models_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

add_executable(viewer_architecture_test viewer_architecture_test.cpp)
target_link_libraries(viewer_architecture_test PRIVATE wedge_viewer GTest::gtest_main)
target_compile_definitions(viewer_architecture_test PRIVATE
  WEDGE_TESTDATA_DIR="${PROJECT_BINARY_DIR}/testdata")
gtest_discover_tests(viewer_architecture_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

add_executable(viewer_fused_test viewer_fused_test.cpp)
target_link_libraries(viewer_fused_test PRIVATE wedge_viewer GTest::gtest_main)
target_compile_definitions(viewer_fused_test PRIVATE WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  WEDGE_TESTDATA_DIR="${PROJECT_BINARY_DIR}/testdata")
gtest_discover_tests(viewer_fused_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT WEDGE_GL_DEBUG=1)

wedge_meshprep_test(meshprep_blender_test meshprep_blender_test.cpp)
target_compile_definitions(meshprep_blender_test PRIVATE WEDGE_MESHPREP_PATH="$<TARGET_FILE:meshprep>"
  WEDGE_BLENDER_EXPORT="${PROJECT_BINARY_DIR}/testdata-blender/blender_scene.glb")
add_dependencies(meshprep_blender_test meshprep)

add_executable(cli_conventions_test cli_conventions_test.cpp)
target_link_libraries(cli_conventions_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(cli_conventions_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cli_conventions_test PRIVATE WEDGE_MESHPREP_PATH="$<TARGET_FILE:meshprep>"
  WEDGE_WEDGEVIEW_PATH="$<TARGET_FILE:wedgeview>" WEDGE_LUTGEN_PATH="$<TARGET_FILE:lutgen>"
  WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data" WEDGE_VERSION="${WEDGE_VERSION}")
add_dependencies(cli_conventions_test meshprep wedgeview lutgen)
gtest_discover_tests(cli_conventions_test DISCOVERY_TIMEOUT 60)

wedge_meshprep_test(formats_obj_test formats_obj_test.cpp)
target_compile_definitions(formats_obj_test PRIVATE WEDGE_TESTDATA_DIR="${PROJECT_BINARY_DIR}/testdata")

# Every example of the READMEs runs as written and prints what the README shows; and the
# check fails on a README whose shown output is stale.
add_test(NAME ReadmeExamplesRunAsWritten
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/readme_examples.py --check
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme_examples)
add_test(NAME ReadmeCheckFailsOnAStaleOutput
  COMMAND sh -c "rm -rf stale_readme && mkdir -p stale_readme && ln -s '${PROJECT_SOURCE_DIR}/data' stale_readme/data && printf '%s\\n' '```sh' 'meshprep build missing.obj -o x   # exit 2' '$ lutgen --version' 'wedgebake lutgen 0.0.0' '```' > stale_readme/README.md && ! python3 '${CMAKE_CURRENT_SOURCE_DIR}/tools/readme_examples.py' --check stale_readme '${PROJECT_BINARY_DIR}' stale_readme_work > stale_readme/log && grep -q 'lutgen --version' stale_readme/log && grep -q '1 of 2 README examples' stale_readme/log && rm -rf stale_readme stale_readme_work"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The installed CMake package builds a project outside the tree that reads an asset, with
# this build's compiler (and, in the sanitizer build, its sanitizers, which the installed
# static libraries need at link time).
if(WEDGE_FUZZ)
  set(WEDGE_CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME InstalledPackageReadsAnAsset
  COMMAND sh -c "$<TARGET_FILE:meshprep> build '${PROJECT_SOURCE_DIR}/data/scenes/courtyard.gltf' -o install_asset -q && '${CMAKE_CURRENT_SOURCE_DIR}/tools/install_consumer.sh' '${PROJECT_SOURCE_DIR}' '${PROJECT_BINARY_DIR}' install_work install_asset/courtyard.glb '${CMAKE_CXX_COMPILER}' '${WEDGE_CONSUMER_FLAGS}'"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
