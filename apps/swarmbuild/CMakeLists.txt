# the demo's target is built into the binary, from the same file users can read
file(READ ${PROJECT_SOURCE_DIR}/examples/shapes/mit.txt SWARMBUILD_DEMO_SHAPE)
configure_file(demo_shape.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_shape.hpp @ONLY)
file(GLOB SWARMBUILD_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(swarmbuild ${SWARMBUILD_APP_SOURCES})
target_include_directories(swarmbuild PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(swarmbuild PRIVATE ${SWARMBUILD_WARNINGS})
target_link_libraries(swarmbuild PRIVATE swarmbuild::render fmt::fmt CLI11::CLI11)
