file(GLOB WEDGE_VIEWER_STAGES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.*.glsl)
wedge_embed_shaders(wedge_viewer_shaders NAME viewer_shaders STAGES ${WEDGE_VIEWER_STAGES}
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/shaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/shaders/interface.def)

wedge_embed_text(wedge_viewer_charts NAME viewer_charts NAMESPACE wedge::viewer::charts
  FILES charts/difference.gp charts/frame_time_vs_wedges.gp charts/speed_vs_accuracy.gp)

# viewer: the GL 4.5 renderer (EGL surfaceless for headless runs), the shadow methods
# behind one interface, the Embree reference and the metrics (docs/architecture.md).
add_library(wedge_viewer STATIC
  bench/bench.cpp
  bench/growth.cpp
  bench/planar.cpp
  bench/reference_curve.cpp
  bench/report_json.cpp
  bench/report_text.cpp
  bench/targets.cpp
  camera.cpp
  frame/difference_chart.cpp
  frame/frame_files.cpp
  frame/frame_targets.cpp
  frame/light_outline.cpp
  frame/metrics.cpp
  geometry/penumbra_wedges.cpp
  geometry/potential_silhouette_wedges.cpp
  geometry/split_wedges.cpp
  gl/context.cpp
  gl/debug_output.cpp
  gl/program.cpp
  gl/window.cpp
  interactive.cpp
  methods/hard_shadows.cpp
  methods/method_registry.cpp
  methods/ray_traced_reference.cpp
  methods/wedge_batched.cpp
  methods/wedge_fused.cpp
  methods/wedge_loop.cpp
  methods/wedge_thesis.cpp
  passes/horizon_clip.cpp
  passes/planar_clip.cpp
  passes/prepared_wedges.cpp
  passes/split_wedge_passes.cpp
  passes/stencil_volumes.cpp
  passes/wedge_shading.cpp
  passes/wedge_term_programs.cpp
  reference/owen_sobol.cpp
  reference/traced_visibility.cpp
  render.cpp
  scene/coverage_table.cpp
  scene/culling.cpp
  scene/scene_gpu.cpp
  scene/table_manifest.cpp)
target_include_directories(wedge_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wedge_viewer PUBLIC wedge_viewer_shaders wedge_meshprep wedge_lutgen glm::glm PkgConfig::EPOXY PkgConfig::EGL glfw
  PRIVATE wedge_viewer_charts embree TBB::tbb nlohmann_json::nlohmann_json)

add_executable(wedgeview cli/main.cpp cli/view.cpp cli/bench.cpp cli/options.cpp
  ${PROJECT_SOURCE_DIR}/core/huge_page_new.cpp)
target_compile_definitions(wedgeview PRIVATE WEDGE_VERSION="${WEDGE_VERSION}")
target_link_libraries(wedgeview PRIVATE wedge_viewer CLI11::CLI11)
