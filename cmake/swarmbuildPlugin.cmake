# swarmbuild_add_plugin(NAME SOURCE...): a plug-in of swarmbuild algorithms (docs/plugins.md),
# built as NAME.so, a module loaded with dlopen (swarmbuild --plugin NAME.so). It links
# swarmbuild::plugin, which gives the headers, C++20 and position-independent code, and nothing
# of swarmbuild's libraries: the program that loads it provides them.
function(swarmbuild_add_plugin name)
  if(ARGC LESS 2)
    message(FATAL_ERROR "swarmbuild_add_plugin(${name}): give the plug-in's sources")
  endif()
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE swarmbuild::plugin)
  set_target_properties(${name} PROPERTIES PREFIX "" SUFFIX ".so")
endfunction()
