# A project of its own that uses swarmbuild as a library, through its installed CMake package:
#   cmake -S examples/library -B build-library -DCMAKE_PREFIX_PATH=<swarmbuild's install prefix>
#   cmake --build build-library && build-library/app
cmake_minimum_required(VERSION 3.25)
project(swarmbuild_library_example LANGUAGES CXX)
find_package(swarmbuild REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app swarmbuild::core)
