# meshprep: model exports -> closed shadow meshes, adjacency, loops, scene tree (docs/architecture.md).
# CGAL is confined to the repair, planar_hole, closure_check, facing, shadow_lod (with its
# collapse policy and face grid, detail/inside_collapse.h and detail/face_grid.h),
# proxy_checks and proxy_sink translation units (shadow_lod's Garland-Heckbert policies
# need Eigen); self_shadow casts its rays with Embree.
add_library(wedge_meshprep STATIC
  asset_check.cpp
  box_tree.cpp
  build_plan.cpp
  caster.cpp
  caster_cache.cpp
  closure_check.cpp
  facing.cpp
  ground_plane.cpp
  light_placement.cpp
  linear_repair.cpp
  lod_tolerance.cpp
  planar_hole.cpp
  proxy_checks.cpp
  proxy_sink.cpp
  repair.cpp
  report.cpp
  scene_build.cpp
  scene_tree.cpp
  self_shadow.cpp
  shadow_bounds.cpp
  shadow_lod.cpp
  sheet_slab.cpp
  silhouette.cpp
  sliver_zip.cpp
  solid_orientation.cpp
  surface_check.cpp)
# GCC 12 reports Eigen's own 4x4 matrix copies (inlined from CGAL's Garland-Heckbert
# quadrics) as maybe-uninitialized; the warning is in Eigen, not in this code.
set_source_files_properties(shadow_lod.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
target_include_directories(wedge_meshprep PUBLIC ${PROJECT_SOURCE_DIR})
# The cache key names the version, so an upgrade never reads an older build's entries.
set_source_files_properties(caster_cache.cpp PROPERTIES COMPILE_DEFINITIONS
  WEDGE_VERSION="${WEDGE_VERSION}")
target_link_libraries(wedge_meshprep PUBLIC wedge_formats TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL CGAL::Eigen3_support embree)

add_executable(meshprep cli/build.cpp cli/inspect.cpp cli/main.cpp cli/plan.cpp
  ${PROJECT_SOURCE_DIR}/core/huge_page_new.cpp)
target_compile_definitions(meshprep PRIVATE WEDGE_VERSION="${WEDGE_VERSION}")
target_link_libraries(meshprep PRIVATE wedge_meshprep CLI11::CLI11)
