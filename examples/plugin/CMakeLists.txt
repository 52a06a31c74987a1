# A plug-in of one's own, built against an installed swarmbuild (README.md in this folder):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<swarmbuild's install prefix> && cmake --build build
# makes build/hesitant.so, which every swarmbuild tool loads with --plugin build/hesitant.so.
cmake_minimum_required(VERSION 3.25)
project(swarmbuild_hesitant_plugin LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(swarmbuild 0.4 REQUIRED)
swarmbuild_add_plugin(hesitant hesitant.cpp)
