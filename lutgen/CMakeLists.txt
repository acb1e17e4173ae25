# lutgen: coverage math, baking, verification, comparison and charts (ARCHITECTURE.md).
add_library(wedge_lutgen STATIC
  ama4d.cpp
  atan2cube.cpp
  convex_polygon.cpp
  ground_truth.cpp
  light_shape.cpp
  loop_coverage.cpp
  projection.cpp
  sphere3d.cpp
  sphere3d_params.cpp
  triangulate.cpp
  version.cpp)
target_include_directories(wedge_lutgen PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(wedge_lutgen PRIVATE WEDGE_VERSION="${WEDGE_VERSION}")
target_link_libraries(wedge_lutgen PUBLIC wedge_formats glm::glm TBB::tbb nlohmann_json::nlohmann_json)
