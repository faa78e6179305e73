# runtime tests: integrators (orders, stability), the simulation driver and eomsim, the diff-test
# harness against hand-written references, and every model's Jacobians against finite
# differences. Test programs are C99 under the same strict warnings as the runtime.
if(NOT TARGET eom_generated)
  message(STATUS "runtime tests need the eom_generated library; skipped")
  return()
endif()

set(_rt_dir ${CMAKE_CURRENT_LIST_DIR}/runtime)
set(_ref_dir ${CMAKE_CURRENT_LIST_DIR}/reference)

# Hand-written transcriptions of the printed equations, and the shared test helpers.
add_library(eom_test_support STATIC
  ${_ref_dir}/oscillator_ref.c
  ${_ref_dir}/tank_ref.c
  ${_rt_dir}/test_util.c)
target_include_directories(eom_test_support PUBLIC ${_ref_dir} ${_rt_dir})
target_compile_options(eom_test_support PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_test_support PUBLIC eom_runtime eom_generated)

foreach(_t difftest_models fd_jacobians order stability errors sim)
  add_executable(runtime_${_t} ${_rt_dir}/test_${_t}.c)
  target_compile_options(runtime_${_t} PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(runtime_${_t} PRIVATE eom_test_support)
  add_test(NAME runtime_${_t} COMMAND runtime_${_t})
endforeach()
