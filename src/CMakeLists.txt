# The core library: one static library, modules as folders, dependencies pointing one way
# (lattice -> shape -> world -> algorithms -> sim -> experiments -> io -> render).
file(GLOB_RECURSE SWARMBUILD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmbuild_core STATIC ${SWARMBUILD_SOURCES})
add_library(swarmbuild::core ALIAS swarmbuild_core)
target_include_directories(swarmbuild_core PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(swarmbuild_core PRIVATE ${SWARMBUILD_WARNINGS})
target_link_libraries(swarmbuild_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json PNG::PNG Threads::Threads)
