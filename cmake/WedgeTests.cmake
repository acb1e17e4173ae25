# wedge_add_test: the one way a test is registered, with the labels that sort it into
# tiers (docs/development.md):
#   unit       hermetic and quick: no GL, no built program, no installed tool or data
#   gl         renders through EGL (llvmpipe); runs with WEDGE_GL_DEBUG=1
#   e2e        runs the built executables (lutgen, meshprep, wedgeview)
#   testdata   reads the real models that `make testdata` derives (libcgal-demo, gltfpack)
#   validator  runs the Khronos glTF validator (`make tools`)
#   blender    reads the Blender exports that `make testdata` makes
#   glslang    checks a shader stage with glslangValidator
#   docs       runs an example of docs/ as written (python3)
# `make test` runs every test; `make test-fast` runs `unit` alone.
#
#   wedge_add_test(NAME SOURCES file...      a GoogleTest program, each test its own ctest
#                  | COMMAND word...         or one shell command
#                  [LIBS target...]          libraries beyond GoogleTest and the fixtures
#                  [TOOLS target...]         executables it runs: each as WEDGE_<TOOL>_PATH
#                  [USES data|testdata|validator|blender|glslang|docs ...]  what it needs
#                  [DEFINES definition...] [GL] [UNIT])
# A test is `unit` only when it says UNIT and needs no TOOLS, GL or USES beyond data.
include(GoogleTest)

function(wedge_add_test name)
  cmake_parse_arguments(ARG "GL;UNIT" "" "SOURCES;COMMAND;LIBS;TOOLS;USES;DEFINES" ${ARGN})
  set(labels "")
  set(defines ${ARG_DEFINES})
  foreach(tool IN LISTS ARG_TOOLS)
    string(TOUPPER ${tool} upper)
    list(APPEND defines WEDGE_${upper}_PATH="$<TARGET_FILE:${tool}>")
    list(APPEND labels e2e)
  endforeach()
  # What each USES word defines; every word but `data` (in the tree) is also a label.
  set(tools_dir WEDGE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tests/tools")
  set(uses_data WEDGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  set(uses_testdata WEDGE_TESTDATA_DIR="${PROJECT_BINARY_DIR}/testdata")
  set(uses_validator WEDGE_NODE_MODULES="${PROJECT_BINARY_DIR}/npm/node_modules" ${tools_dir})
  set(uses_blender WEDGE_BLENDER_EXPORT_DIR="${PROJECT_BINARY_DIR}/testdata-blender")
  set(uses_glslang "")
  set(uses_docs WEDGE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs" ${tools_dir})
  foreach(use IN LISTS ARG_USES)
    if(NOT use MATCHES "^(data|testdata|validator|blender|glslang|docs)$")
      message(FATAL_ERROR "wedge_add_test(${name}): unknown USES ${use}")
    endif()
    list(APPEND defines ${uses_${use}})
    if(NOT use STREQUAL "data")
      list(APPEND labels ${use})
    endif()
  endforeach()
  if(ARG_GL)
    list(APPEND labels gl)
  endif()
  if(ARG_UNIT)
    if(labels)
      message(FATAL_ERROR "wedge_add_test(${name}): a unit test cannot be ${labels}")
    endif()
    set(labels unit)
  endif()
  if(NOT labels)
    message(FATAL_ERROR "wedge_add_test(${name}): say UNIT, GL, TOOLS or USES")
  endif()
  list(REMOVE_DUPLICATES labels)
  set(environment "")
  if(ARG_GL)
    set(environment ENVIRONMENT WEDGE_GL_DEBUG=1)
  endif()

  if(ARG_COMMAND)
    add_test(NAME ${name} COMMAND ${ARG_COMMAND} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}" ${environment})
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} wedge_test_fixtures GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE ${defines})
  if(ARG_TOOLS)
    add_dependencies(${name} ${ARG_TOOLS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS
    PROPERTIES ${environment})
  # gtest_discover_tests passes PROPERTIES through scripts that split a list's semicolons,
  # so a list of labels would arrive as one label and a stray property name. The labels
  # are set by a script of their own instead, which ctest runs after the discovered list.
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${script} "if(${name}_TESTS)\n"
    "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${labels}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()
