# Cyclic coordinates eliminated by Routh's method (tests/routh/): the reduced models against the
# textbook top, their full models, finite differences and a second derivation in GiNaC; the
# positioned errors of the cyclic line are cases of tests/gen/errors/.
if(NOT TARGET eom_generated)
  return()
endif()
set(_routh_dir ${CMAKE_CURRENT_LIST_DIR})
mech_generated_library(eom_routh_models ${_routh_dir}/routh.def)

eom_c_test(routh_test ${_routh_dir}/test_routh.c TEST routh_reduced LIBS eom_mech_support eom_routh_models)

add_executable(routh_second_route ${_routh_dir}/routh_second_route.cpp)
target_compile_options(routh_second_route PRIVATE -Wall -Wextra)
target_link_libraries(routh_second_route PRIVATE eom_routh_models eom_ginac)
add_test(NAME routh_second_route COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:routh_second_route>)
set_tests_properties(routh_second_route PROPERTIES TIMEOUT 60)

# the reduced models' emitted C strict, without allocation or mutable globals, and byte-identical
# across processes, model orders and symbol offsets
add_test(NAME gen_emitted_c_is_strict_routh
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/gen/strict_c.sh ${CMAKE_C_COMPILER} ${CMAKE_CURRENT_BINARY_DIR}/eom_routh_models
          ${PROJECT_SOURCE_DIR}/runtime)
add_test(NAME gen_deterministic_routh
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/gen/determinism.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${_routh_dir}/routh.def ${CMAKE_CURRENT_BINARY_DIR}/eom_routh_models)

add_executable(routh_linearize ${_routh_dir}/routh_linearize.cpp)
target_compile_options(routh_linearize PRIVATE -Wall -Wextra)
target_link_libraries(routh_linearize PRIVATE eom_linearize eom_routh_models)
add_test(NAME routh_linearize COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:routh_linearize>
         ${_routh_dir}/routh.def)
