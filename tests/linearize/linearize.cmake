# Linearization and stability (gen/linearize, tests/linearize/README.md): the library against
# closed-form eigenvalues and characteristic polynomials, finite differences of the compiled rhs
# and its emitted Jacobians; the command line's output and usage errors.
if(NOT TARGET eom_generated)
  message(STATUS "linearize tests need the eom_generated library; skipped")
  return()
endif()
set(_lin_dir ${CMAKE_CURRENT_LIST_DIR})
mech_generated_library(eom_linearize_cases ${_lin_dir}/cases.def)
add_executable(linearize_test ${_lin_dir}/linearize_test.cpp)
target_compile_options(linearize_test PRIVATE -Wall -Wextra)
target_link_libraries(linearize_test PRIVATE eom_linearize eom_linearize_cases eom_generated)
target_include_directories(linearize_test PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
add_test(NAME gen_linearize COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:linearize_test>
         ${EOM_MODELS_DEF} ${_lin_dir}/cases.def)
add_test(NAME gen_linearize_cli COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 bash ${_lin_dir}/cli.sh $<TARGET_FILE:eomgen> ${EOM_MODELS_DEF} ${_lin_dir}/cases.def
         ${_lin_dir}/operating_points.def ${_lin_dir}/not_cyclic.def ${_lin_dir}/verdicts.def)
# The emitted <model>_linearization (operating_points.def) against jac_x, jac_u and central
# differences of the rhs at the point.
mech_generated_library(eom_linearize_op ${_lin_dir}/operating_points.def)
add_executable(linearize_operating_point ${_lin_dir}/test_operating_point.c)
target_compile_options(linearize_operating_point PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(linearize_operating_point PRIVATE eom_linearize_op)
add_test(NAME gen_linearize_operating_point COMMAND linearize_operating_point)
add_test(NAME gen_linearize_latex COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 bash ${_lin_dir}/latex.sh $<TARGET_FILE:eomgen> ${_lin_dir}/operating_points.def)
# Beyond 12 coordinates within an address space limit: a double pendulum with eleven decoupled
# sliders against its closed-form eigenvalues, a 20-link chain against det K / det M.
add_test(NAME gen_linearize_decoupled COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 bash ${_lin_dir}/decoupled.sh $<TARGET_FILE:eomgen>
         ${_lin_dir}/decoupled.def ${PROJECT_SOURCE_DIR}/scripts/nlink.sh $<BOOL:${EOM_SANITIZE}>)
