include(GoogleTest)
function(wedge_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wedge_lutgen GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

wedge_test(lutgen_coverage_test lutgen_coverage_test.cpp)
