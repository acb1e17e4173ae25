# meshprep: model exports -> closed shadow meshes, adjacency, loops, scene tree (ARCHITECTURE.md).
# CGAL is confined to the repair, closure_check and facing translation units.
add_library(wedge_meshprep STATIC
  adjacency.cpp
  closure_check.cpp
  facing.cpp
  repair.cpp
  scene_tree.cpp
  shadow_bounds.cpp
  shadow_mesh.cpp
  silhouette.cpp)
target_include_directories(wedge_meshprep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wedge_meshprep PUBLIC wedge_formats TBB::tbb PRIVATE CGAL::CGAL)
