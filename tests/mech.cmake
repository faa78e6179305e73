# Mechanical-model tests (all named mech_*): the generated helicopter and double pendulum against
# the hand-written references in tests/reference/, energy conservation under RK4, mass-matrix
# form against `option explicit`, error codes at a singular mass matrix and non-finite states,
# and helicopter physics that does not depend on the generator. C99 under the strict warnings.
if(NOT TARGET eom_generated)
  message(STATUS "mech tests need the eom_generated library; skipped")
  return()
endif()

set(_mech_dir ${CMAKE_CURRENT_LIST_DIR}/mech)
set(_mech_ref_dir ${CMAKE_CURRENT_LIST_DIR}/reference)

# The two hand-written references and the shared helpers.
add_library(eom_mech_support STATIC
  ${_mech_ref_dir}/helicopter_ref.c
  ${_mech_ref_dir}/double_pendulum_ref.c
  ${_mech_dir}/mech_util.c)
target_include_directories(eom_mech_support PUBLIC ${_mech_ref_dir} ${_mech_dir})
target_compile_options(eom_mech_support PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_mech_support PUBLIC eom_runtime m)

foreach(_t helicopter_difftest double_pendulum_difftest)
  add_executable(mech_${_t} ${_mech_dir}/test_${_t}.c)
  target_compile_options(mech_${_t} PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(mech_${_t} PRIVATE eom_mech_support eom_generated)
  add_test(NAME mech_${_t} COMMAND mech_${_t})
  set_tests_properties(mech_${_t} PROPERTIES TIMEOUT 60)
endforeach()
