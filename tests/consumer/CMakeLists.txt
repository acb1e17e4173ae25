# A project outside wedgebake's tree that links the installed package, the way an engine's
# asset pipeline would (tests/tools/install_consumer.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(wedgebake_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(wedgebake 0.1 CONFIG REQUIRED)
add_executable(read_asset read_asset.cpp)
target_link_libraries(read_asset PRIVATE wedgebake::formats)
