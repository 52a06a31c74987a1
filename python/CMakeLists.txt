# The Python module: `import swarmbuild` from build/python (PYTHONPATH=build/python), installed
# into the Python's dist-packages layout under the prefix (docs/python.md). A package folder:
# swarmbuild/__init__.py (sweep() of a dict) over the compiled swarmbuild/_core.
pybind11_add_module(swarmbuild_python MODULE module.cpp convert.cpp world.cpp recording.cpp controller.cpp sweep.cpp plugins.cpp
                    workers.cpp)
set_target_properties(swarmbuild_python PROPERTIES OUTPUT_NAME _core
                                                   LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/swarmbuild)
target_compile_options(swarmbuild_python PRIVATE ${SWARMBUILD_WARNINGS})
target_link_libraries(swarmbuild_python PRIVATE swarmbuild_render swarmbuild_io fmt::fmt)
# plug-ins loaded from Python (swarmbuild.load_plugin) resolve the core's symbols in the module
swarmbuild_export_core(swarmbuild_python)
# the pure-Python files beside it: the package, its keywords' list, their signatures, the stub
# (__init__.pyi, made by `python3 -m swarmbuild._stubs`, checked by tests/python/test_introspection.py)
set(SWARMBUILD_PYTHON_FILES __init__.py _keywords.py _rules.py _signatures.py _stubs.py __init__.pyi py.typed)
foreach(file IN LISTS SWARMBUILD_PYTHON_FILES)
  configure_file(swarmbuild/${file} ${PROJECT_BINARY_DIR}/python/swarmbuild/${file} COPYONLY)
endforeach()

set(SWARMBUILD_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages"
    CACHE STRING "Where `cmake --install` puts the swarmbuild Python package, under the prefix")
install(TARGETS swarmbuild_python LIBRARY DESTINATION ${SWARMBUILD_PYTHON_INSTALL_DIR}/swarmbuild)
list(TRANSFORM SWARMBUILD_PYTHON_FILES PREPEND swarmbuild/)
install(FILES ${SWARMBUILD_PYTHON_FILES} DESTINATION ${SWARMBUILD_PYTHON_INSTALL_DIR}/swarmbuild)
