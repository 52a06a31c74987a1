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
