# Float emission (eomgen --real float, docs/generator.md "Print contexts"): every model of
# models.def emitted in float, compiled under the float warnings by gcc and clang, grepped for a
# double literal or function, refused by a build of the other type, and compared against the
# double models (rhs, jac_x, jac_u; a fixed-step double pendulum run).
set(EOM_FLOAT_DIR ${CMAKE_CURRENT_BINARY_DIR}/float_generated)
set(EOM_FLOAT_SOURCES ${EOM_FLOAT_DIR}/eom_models.c)
foreach(_name IN LISTS EOM_MODEL_NAMES)
  list(APPEND EOM_FLOAT_SOURCES ${EOM_FLOAT_DIR}/${_name}.c)
endforeach()
add_custom_command(
  OUTPUT ${EOM_FLOAT_DIR}/.stamp
  BYPRODUCTS ${EOM_FLOAT_SOURCES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${EOM_FLOAT_DIR}
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen> --real float --templates ${PROJECT_SOURCE_DIR}/templates
          --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/eomgen-float-cache -o ${EOM_FLOAT_DIR} ${EOM_MODELS_DEF}
  COMMAND ${CMAKE_COMMAND} -E touch ${EOM_FLOAT_DIR}/.stamp
  DEPENDS eomgen ${EOM_MODELS_DEF} ${EOM_TEMPLATE_FILES}
  COMMENT "eomgen --real float: generating models from models.def"
  VERBATIM)
add_custom_target(eom_generate_float DEPENDS ${EOM_FLOAT_DIR}/.stamp)

# The float warnings of issue 19, with the project's strict C flags.
set(EOM_FLOAT_C_FLAGS ${EOM_STRICT_C_FLAGS} -Wfloat-conversion -DEOM_REAL_IS_FLOAT)

add_executable(float_dump ${CMAKE_CURRENT_SOURCE_DIR}/float/float_dump.c ${EOM_FLOAT_SOURCES})
add_dependencies(float_dump eom_generate_float)
target_include_directories(float_dump PRIVATE ${EOM_FLOAT_DIR} ${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR}/float)
target_compile_options(float_dump PRIVATE ${EOM_FLOAT_C_FLAGS})
target_link_libraries(float_dump PRIVATE m)

add_executable(float_compare ${CMAKE_CURRENT_SOURCE_DIR}/float/float_compare.c)
target_include_directories(float_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/float)
target_compile_options(float_compare PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(float_compare PRIVATE eom_generated m)
add_test(NAME float_vs_double
         COMMAND sh -c "\"$1\" > float_dump.txt && \"$2\" < float_dump.txt" sh $<TARGET_FILE:float_dump> $<TARGET_FILE:float_compare>)
set_tests_properties(float_vs_double PROPERTIES TIMEOUT 120)

# gcc and clang over every float file; the text has no double literal or function; each header
# refuses a build of the other type.
add_test(NAME float_strict_compile
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/float/strict_compile.sh ${EOM_FLOAT_DIR} ${EOM_GENERATED_DIR} ${PROJECT_SOURCE_DIR}/runtime)
set_tests_properties(float_strict_compile PROPERTIES TIMEOUT 600)

add_test(NAME float_real_line
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/float/real_line.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${EOM_MODELS_DEF})
set_tests_properties(float_real_line PROPERTIES TIMEOUT 300)

# The articulated spelling's float C (rhs, jac_x and jac_u by the recursion, tests/mech/articulated.def
# under --spelling articulated): the same checks, against that file's double C of tests/mech.cmake.
add_test(NAME float_strict_articulated
         COMMAND sh -c "rm -rf \"$3\" && \"$1\" --real float --spelling articulated --templates \"$2\" -o \"$3\" \"$4\" && sh \"$5\" \"$3\" \"$6\" \"$7\""
                 sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${CMAKE_CURRENT_BINARY_DIR}/float_articulated
                 ${CMAKE_CURRENT_SOURCE_DIR}/mech/articulated.def ${CMAKE_CURRENT_SOURCE_DIR}/float/strict_compile.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_articulated ${PROJECT_SOURCE_DIR}/runtime)
set_tests_properties(float_strict_articulated PROPERTIES TIMEOUT 300 ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
# the same with jac_x as loops over the state columns (gen/emit/articulated_loops.h)
add_test(NAME float_strict_articulated_loops
         COMMAND sh -c "rm -rf \"$3\" && \"$1\" --real float --spelling articulated --jac-x-form loops --templates \"$2\" -o \"$3\" \"$4\" && grep -q _jac_x_loops0 \"$3\"/rig_ab.c && sh \"$5\" \"$3\" \"$6\" \"$7\""
                 sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${CMAKE_CURRENT_BINARY_DIR}/float_articulated_loops
                 ${CMAKE_CURRENT_SOURCE_DIR}/mech/articulated.def ${CMAKE_CURRENT_SOURCE_DIR}/float/strict_compile.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_articulated ${PROJECT_SOURCE_DIR}/runtime)
set_tests_properties(float_strict_articulated_loops PROPERTIES TIMEOUT 300 ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
# The loop form in float against its double (float_dump.c and float_compare.c with the tree of
# scripts/tree.sh 1 as their registry: tests/mech.cmake's tree8l, jac_x as loops, both types).
if(TARGET eom_mech_tree8l)
  set(_float_loops_dir ${CMAKE_CURRENT_BINARY_DIR}/float_loops)
  add_custom_command(
    OUTPUT ${_float_loops_dir}/tree8l.c ${_float_loops_dir}/eom_models.c
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_float_loops_dir}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen> --real float --spelling articulated
            --jac-x-form loops --templates ${PROJECT_SOURCE_DIR}/templates -o ${_float_loops_dir} ${_loops_dir}/tree8l.def
    DEPENDS eomgen ${_loops_dir}/tree8l.def ${EOM_TEMPLATE_FILES}
    COMMENT "eomgen --real float: the tree with jac_x as loops"
    VERBATIM)
  add_executable(float_dump_loops ${CMAKE_CURRENT_SOURCE_DIR}/float/float_dump.c ${_float_loops_dir}/tree8l.c ${_float_loops_dir}/eom_models.c)
  target_include_directories(float_dump_loops PRIVATE ${_float_loops_dir} ${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR}/float)
  target_compile_options(float_dump_loops PRIVATE ${EOM_FLOAT_C_FLAGS})
  target_link_libraries(float_dump_loops PRIVATE m)
  add_executable(float_compare_loops ${CMAKE_CURRENT_SOURCE_DIR}/float/float_compare.c)
  target_include_directories(float_compare_loops PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/float)
  target_compile_options(float_compare_loops PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(float_compare_loops PRIVATE eom_mech_tree8l m)
  add_test(NAME float_vs_double_loops
           COMMAND sh -c "grep -q _jac_x_loops0 \"$3\"/tree8l.c && \"$1\" > float_dump_loops.txt && \"$2\" < float_dump_loops.txt"
                   sh $<TARGET_FILE:float_dump_loops> $<TARGET_FILE:float_compare_loops> ${_float_loops_dir})
  set_tests_properties(float_vs_double_loops PROPERTIES TIMEOUT 120)
endif()

# A constant that float cannot hold is a positioned error of the model: tests/gen/errors/float_*.def.
