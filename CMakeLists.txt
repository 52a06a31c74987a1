cmake_minimum_required(VERSION 3.25)
project(swarmbuild VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
include(GNUInstallDirs)

option(SWARMBUILD_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(SWARMBUILD_BUILD_BENCH "Build the Google Benchmark suite" ${PROJECT_IS_TOP_LEVEL})
option(SWARMBUILD_WERROR "Treat warnings as errors" OFF)
option(SWARMBUILD_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SWARMBUILD_MPI "Build sweeps over MPI ranks (mpirun -n K swarmbuild sweep) when MPI is found" ON)
option(SWARMBUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang only), the libraries instrumented for them" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# warnings and sanitizers only for swarmbuild's own build, never forced on a parent project
set(SWARMBUILD_WARNINGS "")
if(PROJECT_IS_TOP_LEVEL)
  set(SWARMBUILD_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  if(SWARMBUILD_WERROR)
    list(APPEND SWARMBUILD_WARNINGS -Werror)
  endif()
  if(SWARMBUILD_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
  endif()
  # libFuzzer: every library gets the fuzzer's coverage hooks and the sanitizers; only the fuzz
  # targets link the fuzzer's main (fuzz/CMakeLists.txt)
  if(SWARMBUILD_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "SWARMBUILD_FUZZ=ON needs clang (libFuzzer is part of clang), but the C++ compiler is "
                          "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}: configure a new build folder with "
                          "-DCMAKE_CXX_COMPILER=clang++")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
  endif()
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
# MPI (OpenMPI from Debian) is optional: without it `sweep` under mpirun says how to get it
set(SWARMBUILD_WITH_MPI OFF)
if(SWARMBUILD_MPI)
  enable_language(C)  # FindMPI's C component checks with the C compiler
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(SWARMBUILD_WITH_MPI ON)
  endif()
endif()
message(STATUS "swarmbuild: MPI sweeps ${SWARMBUILD_WITH_MPI}")

add_subdirectory(src)
add_subdirectory(apps/swarmbuild)

# --- install: the libraries, the headers, the CLI, the plotting script, the CMake package --------
install(TARGETS swarmbuild_core swarmbuild_experiments swarmbuild_io swarmbuild_render EXPORT swarmbuildTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS swarmbuild RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/swarmbuild DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(PROGRAMS scripts/plot_reproduce.py scripts/plot_faults.py DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmbuild/scripts)
install(EXPORT swarmbuildTargets NAMESPACE swarmbuild:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbuild)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/swarmbuildConfig.cmake.in ${PROJECT_BINARY_DIR}/swarmbuildConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbuild)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/swarmbuildConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/swarmbuildConfig.cmake ${PROJECT_BINARY_DIR}/swarmbuildConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbuild)

if(SWARMBUILD_FUZZ AND PROJECT_IS_TOP_LEVEL)
  add_subdirectory(fuzz)
endif()
if(SWARMBUILD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWARMBUILD_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
