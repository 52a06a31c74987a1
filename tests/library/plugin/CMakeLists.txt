# The smallest plug-in project, built against an installed swarmbuild (tests/library/plugin.sh):
#   cmake -S tests/library/plugin -B build-plugin -DCMAKE_PREFIX_PATH=<swarmbuild's install prefix>
#   cmake --build build-plugin && swarmbuild --plugin build-plugin/minimal.so algorithms
cmake_minimum_required(VERSION 3.25)
project(swarmbuild_minimal_plugin LANGUAGES CXX)
find_package(swarmbuild REQUIRED)
swarmbuild_add_plugin(minimal minimal.cpp)
