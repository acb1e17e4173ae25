# A project outside wedgebake's tree that links the installed package, the way an engine's
# asset pipeline would (tests/tools/install_consumer.sh builds and runs it).
cmake_minimum_required(VERSION 3.25)
project(wedgebake_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(wedgebake 0.1 CONFIG REQUIRED)
find_package(GTest REQUIRED)
add_executable(installed_reader_test installed_reader_test.cpp)
target_link_libraries(installed_reader_test PRIVATE wedgebake::formats GTest::gtest)
