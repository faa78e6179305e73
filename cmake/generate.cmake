# Runs the generator over models.def into ${EOM_GENERATED_DIR} and builds the emitted C.
#
# The generator writes a file only when its content changed (atomically, via rename) and skips the
# derivation of a model whose source text, templates and generator binary are unchanged (its cache
# lives in the build tree). A stamp file is the command's output so that unchanged models keep their
# timestamps and are not recompiled.
set(EOM_MODELS_DEF ${PROJECT_SOURCE_DIR}/models.def)
set(EOM_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${EOM_MODELS_DEF})

file(STRINGS ${EOM_MODELS_DEF} _model_lines REGEX "^[ \t]*model[ \t]+[A-Za-z_][A-Za-z0-9_]*")
set(EOM_MODEL_NAMES "")
foreach(_line IN LISTS _model_lines)
  string(REGEX REPLACE "^[ \t]*model[ \t]+([A-Za-z_][A-Za-z0-9_]*).*" "\\1" _name "${_line}")
  list(APPEND EOM_MODEL_NAMES ${_name})
endforeach()

set(EOM_GENERATED_SOURCES ${EOM_GENERATED_DIR}/eom_models.c)
set(EOM_GENERATED_FILES ${EOM_GENERATED_DIR}/eom_models.c)
foreach(_name IN LISTS EOM_MODEL_NAMES)
  list(APPEND EOM_GENERATED_SOURCES ${EOM_GENERATED_DIR}/${_name}.c)
  list(APPEND EOM_GENERATED_FILES ${EOM_GENERATED_DIR}/${_name}.c ${EOM_GENERATED_DIR}/${_name}.h)
endforeach()

file(GLOB EOM_TEMPLATE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
add_custom_command(
  OUTPUT ${EOM_GENERATED_DIR}/.stamp
  BYPRODUCTS ${EOM_GENERATED_FILES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${EOM_GENERATED_DIR}
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen> --templates ${PROJECT_SOURCE_DIR}/templates
          --cache-dir ${PROJECT_BINARY_DIR}/eomgen-cache -o ${EOM_GENERATED_DIR} ${EOM_MODELS_DEF}
  COMMAND ${CMAKE_COMMAND} -E touch ${EOM_GENERATED_DIR}/.stamp
  DEPENDS eomgen ${EOM_MODELS_DEF} ${EOM_TEMPLATE_FILES}
  COMMENT "eomgen: generating models from models.def"
  VERBATIM)
add_custom_target(eom_generate DEPENDS ${EOM_GENERATED_DIR}/.stamp)

add_library(eom_generated STATIC ${EOM_GENERATED_SOURCES})
add_dependencies(eom_generated eom_generate)
target_include_directories(eom_generated PUBLIC ${EOM_GENERATED_DIR} ${PROJECT_SOURCE_DIR}/runtime)
target_compile_options(eom_generated PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_generated PUBLIC m)

# Copies the freshly generated files into the committed generated/ (run after changing models.def,
# gen/, templates/ or runtime/tableaus.txt; the staleness tests fail until you do).
# It also reprints the runtime's explicit step kernels and C tableaus from runtime/tableaus.txt.
add_custom_target(update-generated
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${EOM_GENERATED_FILES} ${PROJECT_SOURCE_DIR}/generated/
  COMMAND $<TARGET_FILE:eomgen> erk-kernels --tableaus ${PROJECT_SOURCE_DIR}/runtime/tableaus.txt
          -o ${PROJECT_SOURCE_DIR}/runtime
  DEPENDS eom_generate
  COMMENT "copying ${EOM_GENERATED_DIR} into generated/; printing runtime/eom_erk_kernels.c and eom_tableau.c")
