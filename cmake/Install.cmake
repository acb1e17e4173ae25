# Install rules: the three tools, and the asset reader and writer as a CMake package
# (wedgebakeConfig.cmake.in) so that an engine's build can link it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS lutgen meshprep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(WEDGE_BUILD_VIEWER)
  install(TARGETS wedgeview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set_target_properties(wedge_formats PROPERTIES EXPORT_NAME formats)
set_target_properties(wedge_core PROPERTIES EXPORT_NAME core)
install(TARGETS wedge_formats wedge_core EXPORT wedgebakeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The public headers only: formats/detail/ stays private.
install(FILES formats/adjacency.h formats/area_normal.h formats/shadow_mesh.h formats/aabb.h formats/exr_table.h formats/image_files.h formats/json_nesting.h
  formats/light_shape.h formats/light_texture.h formats/mesh_import.h formats/scene_import.h formats/shadow_asset.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wedgebake/formats)
install(FILES formats/WEDGE_shadow_asset.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES core/errors.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wedgebake/core)

set(WEDGE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/wedgebake)
install(EXPORT wedgebakeTargets NAMESPACE wedgebake:: DESTINATION ${WEDGE_PACKAGE_DIR})
configure_package_config_file(cmake/wedgebakeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/wedgebakeConfig.cmake INSTALL_DESTINATION ${WEDGE_PACKAGE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wedgebakeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wedgebakeConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/wedgebakeConfigVersion.cmake DESTINATION ${WEDGE_PACKAGE_DIR})
