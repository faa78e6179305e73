# eomgen_add_models: generates C from a model file at build time and builds it into a target.
# Included by the project's own build (the in-tree generator, runtime and templates) and by the
# installed package's eomgenConfig.cmake (the installed ones); both first set the global property
# EOMGEN_TEMPLATES_DIR and define the targets eomgen::eomgen, eomgen::runtime and, where it is
# built, eomgen::runtime_float. docs/package.md describes the function.

# The names of the models in the model file DEF, in file order, into OUT.
function(eomgen_model_names def out)
  file(STRINGS ${def} lines REGEX "^[ \t]*model[ \t]+[A-Za-z_][A-Za-z0-9_]*")
  set(names "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*model[ \t]+([A-Za-z_][A-Za-z0-9_]*).*" "\\1" name "${line}")
    list(APPEND names ${name})
  endforeach()
  set(${out} ${names} PARENT_SCOPE)
endfunction()

# eomgen_add_models(TARGET target MODELS file.def [REAL float|double] [OUTPUT_DIR dir]
#                   [MODEL name...] [REGISTRY])
function(eomgen_add_models)
  cmake_parse_arguments(ARG "REGISTRY" "TARGET;REAL;OUTPUT_DIR" "MODELS;MODEL" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "eomgen_add_models: unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_TARGET OR NOT TARGET ${ARG_TARGET})
    message(FATAL_ERROR "eomgen_add_models: TARGET must name an existing target (got '${ARG_TARGET}')")
  endif()
  list(LENGTH ARG_MODELS nfiles)
  if(NOT nfiles EQUAL 1)
    message(FATAL_ERROR "eomgen_add_models: MODELS takes one model file (call the function once per file)")
  endif()
  set(runtime eomgen::runtime)
  set(real_option "")
  if(ARG_REAL STREQUAL "float")
    if(NOT TARGET eomgen::runtime_float)
      message(FATAL_ERROR "eomgen_add_models: REAL float needs eomgen::runtime_float, which this eomgen was built without")
    endif()
    set(runtime eomgen::runtime_float)
    set(real_option --real float)
  elseif(ARG_REAL STREQUAL "double")
    set(real_option --real double)
  elseif(ARG_REAL)
    message(FATAL_ERROR "eomgen_add_models: REAL is float or double, not '${ARG_REAL}'")
  endif()
  if(ARG_REGISTRY AND ARG_MODEL)
    message(FATAL_ERROR "eomgen_add_models: REGISTRY lists every model of the file and cannot go with MODEL")
  endif()

  get_filename_component(def ${ARG_MODELS} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT EXISTS ${def})
    message(FATAL_ERROR "eomgen_add_models: no model file ${def}")
  endif()
  get_filename_component(stem ${def} NAME_WE)
  set(key ${ARG_TARGET}_${stem})
  if(ARG_OUTPUT_DIR)
    get_filename_component(out ${ARG_OUTPUT_DIR} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_BINARY_DIR})
  else()
    set(out ${CMAKE_CURRENT_BINARY_DIR}/eomgen/${key})
  endif()
  if(TARGET ${key}_eomgen)
    message(FATAL_ERROR "eomgen_add_models: ${def} is already generated for ${ARG_TARGET}")
  endif()

  # The model names come from the file at configure time; a model added to it reconfigures.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${def})
  eomgen_model_names(${def} names)
  set(select "")
  if(ARG_MODEL)
    foreach(name IN LISTS ARG_MODEL)
      if(NOT name IN_LIST names)
        message(FATAL_ERROR "eomgen_add_models: no model named '${name}' in ${def} (it has: ${names})")
      endif()
      list(APPEND select --model ${name})
    endforeach()
    set(names ${ARG_MODEL})
  endif()
  if(NOT names)
    message(FATAL_ERROR "eomgen_add_models: ${def} has no model")
  endif()

  set(sources "")
  set(files ${out}/eom_models.c)
  foreach(name IN LISTS names)
    list(APPEND sources ${out}/${name}.c)
    list(APPEND files ${out}/${name}.c ${out}/${name}.h)
  endforeach()
  if(ARG_REGISTRY)
    list(APPEND sources ${out}/eom_models.c)
  endif()

  get_property(templates GLOBAL PROPERTY EOMGEN_TEMPLATES_DIR)
  file(GLOB template_files ${templates}/*.in)
  # eomgen rewrites only the files whose content changed, so the stamp, not the files, is the
  # command's output: an unchanged model is not recompiled. The cache skips the derivation of
  # models whose text did not change.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/eomgen-work/${key})
  get_target_property(generator eomgen::eomgen ALIASED_TARGET)
  if(NOT generator)
    set(generator eomgen::eomgen)
  endif()
  add_custom_command(
    OUTPUT ${work}/stamp
    BYPRODUCTS ${files}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out} ${work}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen::eomgen>
            ${real_option} --templates ${templates} --cache-dir ${work}/cache ${select} -o ${out} ${def}
    COMMAND ${CMAKE_COMMAND} -E touch ${work}/stamp
    DEPENDS ${generator} ${def} ${template_files}
    COMMENT "eomgen: generating ${names} from ${def}"
    VERBATIM)
  add_custom_target(${key}_eomgen DEPENDS ${work}/stamp)
  add_dependencies(${ARG_TARGET} ${key}_eomgen)
  target_sources(${ARG_TARGET} PRIVATE ${sources})
  target_include_directories(${ARG_TARGET} PUBLIC $<BUILD_INTERFACE:${out}>)
  target_link_libraries(${ARG_TARGET} PUBLIC ${runtime})
endfunction()
