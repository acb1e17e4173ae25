# core: the plumbing every tool shares, below every other room (docs/architecture.md): errors
# with their exit codes, the CLI main, progress, atomic and durable writes, temporary and
# output paths, JSON reports, file checks, SHA-256, and the few geometry helpers (one
# orthonormal basis, one Newell normal) that both the baking and the runtime use.
# huge_page_new.cpp is linked into each executable, not into this library.
add_library(wedge_core STATIC
  atomic_file.cpp
  durable_file.cpp
  file_io.cpp
  json_report.cpp
  output_paths.cpp
  progress.cpp
  sha256.cpp
  suggest.cpp
  temporary_files.cpp)
target_include_directories(wedge_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(wedge_core PUBLIC nlohmann_json::nlohmann_json glm::glm
  PRIVATE PkgConfig::CRYPTO)
