# formats: every on-disk format (docs/architecture.md). Nothing here includes lutgen/meshprep/viewer.
add_library(wedge_formats STATIC
  adjacency.cpp
  draco_codec.cpp
  exr_channels.cpp
  exr_header_check.cpp
  exr_memory.cpp
  exr_table.cpp
  gltf_accessors.cpp
  gltf_extras.cpp
  glb_builder.cpp
  gltf_import.cpp
  gltf_wedge_light.cpp
  gltf_load.cpp
  gltf_values.cpp
  half_edges.cpp
  image_files.cpp
  json_nesting.cpp
  light_texture.cpp
  mesh_header_check.cpp
  ply_list_check.cpp
  mesh_import.cpp
  obj_reader.cpp
  openmesh_soup.cpp
  scene_import.cpp
  shadow_asset_read.cpp
  shadow_asset_write.cpp
  shadow_mesh.cpp)
target_include_directories(wedge_formats PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(wedge_formats PUBLIC wedge_core OpenEXR::OpenEXR Imath::Imath nlohmann_json::nlohmann_json
  PRIVATE OpenMeshCore TinyGLTF::TinyGLTF draco::draco
  PRIVATE PkgConfig::PNG)
