# the demo's target is built into the binary, from the same file users can read
file(READ ${PROJECT_SOURCE_DIR}/examples/shapes/mit.txt SWARMBUILD_DEMO_SHAPE)
configure_file(demo_shape.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_shape.hpp @ONLY)
# the command line (every command, option and check) is a library, so that fuzz/cli_fuzz.cpp
# parses exactly what the program parses; the program is main.cpp over it
file(GLOB SWARMBUILD_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SWARMBUILD_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(swarmbuild_cli STATIC ${SWARMBUILD_APP_SOURCES})
target_include_directories(swarmbuild_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(swarmbuild_cli PRIVATE ${SWARMBUILD_WARNINGS})
target_link_libraries(swarmbuild_cli PUBLIC swarmbuild::render fmt::fmt CLI11::CLI11)
# where `reproduce` finds its plotting script in a build tree (installed: <prefix>/share/swarmbuild/scripts)
target_compile_definitions(swarmbuild_cli PRIVATE SWARMBUILD_BUILD_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

add_executable(swarmbuild main.cpp)
target_compile_options(swarmbuild PRIVATE ${SWARMBUILD_WARNINGS})
target_link_libraries(swarmbuild PRIVATE swarmbuild_cli)
# plug-ins (docs/plugins.md) call into the core: the program holds all of it and exports its
# symbols to the libraries it loads (the code is compiled as before: the speed is the same)
swarmbuild_export_core(swarmbuild)

# MPI sweeps (docs/cluster.md): only the program links MPI, through mpi/; the CLI library, its
# tests and the fuzzer never do
if(SWARMBUILD_WITH_MPI)
  add_library(swarmbuild_mpi STATIC mpi/mpi_cluster.cpp)
  target_compile_options(swarmbuild_mpi PRIVATE ${SWARMBUILD_WARNINGS})
  target_link_libraries(swarmbuild_mpi PUBLIC swarmbuild_cli PRIVATE MPI::MPI_C)
  # the C API only: OpenMPI's mpi.h would pull in its deprecated C++ bindings from C++
  target_compile_definitions(swarmbuild_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_link_libraries(swarmbuild PRIVATE swarmbuild_mpi)
  target_compile_definitions(swarmbuild PRIVATE SWARMBUILD_WITH_MPI=1)
endif()
