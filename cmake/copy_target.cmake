# eom_copy_target(FROM TO TYPE): a library TO of TYPE (STATIC, SHARED) built from the sources of
# the target FROM with its compile options, definitions, include directories and link libraries,
# and the options FROM's directory sets on single sources: a variant of a target (eomsim's
# main program as a library, cmake/install.cmake) that follows the target when its sources change.
function(eom_copy_target from to type)
  get_target_property(dir ${from} SOURCE_DIR)
  get_target_property(sources ${from} SOURCES)
  set(absolute "")
  foreach(src IN LISTS sources)
    get_filename_component(src ${src} ABSOLUTE BASE_DIR ${dir})
    get_source_file_property(options ${src} DIRECTORY ${dir} COMPILE_OPTIONS)
    if(options)
      set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS "${options}")
    endif()
    list(APPEND absolute ${src})
  endforeach()
  add_library(${to} ${type} ${absolute})
  foreach(property COMPILE_OPTIONS COMPILE_DEFINITIONS INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES
                   LINK_LIBRARIES INTERFACE_LINK_LIBRARIES INTERFACE_COMPILE_DEFINITIONS)
    get_target_property(value ${from} ${property})
    if(value)
      set_property(TARGET ${to} PROPERTY ${property} "${value}")
    endif()
  endforeach()
endfunction()
