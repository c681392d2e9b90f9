# A CMake consumer of the installed libp2geom: find_package finds
# p2geomConfig.cmake (under lib/<multiarch>/cmake/p2geom of the prefix; for
# a prefix of your own, -DCMAKE_PREFIX_PATH=that/prefix), and the imported
# target p2geom::p2geom brings the include directory and the library.  The
# program is the C++ example's (examples/cxx), so that all the consumers
# print the same; CMake records the library's directory as its run path.
#
#   cmake -S examples/cmake -B build-example && cmake --build build-example
#   ./build-example/p2geom-example
cmake_minimum_required(VERSION 3.13)
project(p2geom-example LANGUAGES CXX)

find_package(p2geom 1.2 REQUIRED)
message(STATUS "p2geom ${p2geom_VERSION} from ${p2geom_DIR}")

add_executable(p2geom-example ../cxx/example.cpp)
set_target_properties(p2geom-example PROPERTIES
  CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(p2geom-example PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(p2geom-example PRIVATE p2geom::p2geom)
