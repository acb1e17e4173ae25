# lutgen: coverage math, baking, verification, comparison and charts (docs/architecture.md).
wedge_embed_text(wedge_lutgen_charts NAME lutgen_charts NAMESPACE wedge::charts
  FILES charts/error_vs_bytes.gp charts/error_vs_cost.gp charts/method_error_vs_cost.gp
  charts/fused_error_vs_samples.gp)
add_library(wedge_lutgen STATIC
  ama4d.cpp
  asset_planar_light.cpp
  fit_for_asset.cpp
  ama4d_sector_triangle.cpp
  chart.cpp
  compare.cpp
  atan2cube.cpp
  convex_polygon.cpp
  error_stats.cpp
  fit.cpp
  fused_casters.cpp
  fused_coverage.cpp
  gnuplot.cpp
  ground_truth.cpp
  light_samples.cpp
  light_shape.cpp
  loop_coverage.cpp
  methods.cpp
  planar_light.cpp
  planar_light_sampler.cpp
  planar_methods.cpp
  projection.cpp
  scene.cpp
  sphere3d.cpp
  sphere3d_params.cpp
  table_file.cpp
  triangulate.cpp
  union_coverage.cpp
  verify.cpp
  version.cpp)
target_include_directories(wedge_lutgen PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(wedge_lutgen PRIVATE WEDGE_VERSION="${WEDGE_VERSION}")
# CGAL is confined to union_coverage.cpp (the exact polygon union). Under the sanitizers
# its Arrangement_2 face iterators trip UBSan's vptr check: CGAL static_casts its
# In_place_list iterators to the filtered iterator that wraps them (CGAL's headers, not
# this code), so that one check is off for that one file.
if(WEDGE_FUZZ)
  set_source_files_properties(union_coverage.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
target_link_libraries(wedge_lutgen PRIVATE wedge_lutgen_charts CGAL::CGAL PUBLIC wedge_formats glm::glm TBB::tbb nlohmann_json::nlohmann_json)

add_executable(lutgen
  cli/bake.cpp
  cli/chart.cpp
  cli/compare.cpp
  cli/fit.cpp
  cli/main.cpp
  cli/verify.cpp
  ${PROJECT_SOURCE_DIR}/core/huge_page_new.cpp)
target_link_libraries(lutgen PRIVATE wedge_lutgen CLI11::CLI11)
target_compile_definitions(lutgen PRIVATE WEDGE_VERSION="${WEDGE_VERSION}")
