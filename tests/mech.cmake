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

foreach(_t helicopter_difftest double_pendulum_difftest energy errors helicopter_physics kapitza)
  add_executable(mech_${_t} ${_mech_dir}/test_${_t}.c)
  target_compile_options(mech_${_t} PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(mech_${_t} PRIVATE eom_mech_support eom_generated)
  add_test(NAME mech_${_t} COMMAND mech_${_t})
  set_tests_properties(mech_${_t} PROPERTIES TIMEOUT 60)
endforeach()

# Mass-matrix form against `option explicit`: explicit_pair.def holds each model twice, and is
# generated at build time into its own directory and library. That run's eom_models.c (a second
# eom_all_models registry) is NOT compiled: the pairs are used through their descriptors only.
set(_pair_dir ${CMAKE_CURRENT_BINARY_DIR}/mech_pairs)
set(_pair_def ${_mech_dir}/explicit_pair.def)
set(_pair_models dp_mm dp_ex heli_mm heli_ex top_mm top_ex ks_mm ks_ex)
set(_pair_args "")
set(_pair_sources "")
set(_pair_files ${_pair_dir}/eom_models.c)
foreach(_m IN LISTS _pair_models)
  list(APPEND _pair_args --model ${_m})
  list(APPEND _pair_sources ${_pair_dir}/${_m}.c)
  list(APPEND _pair_files ${_pair_dir}/${_m}.c ${_pair_dir}/${_m}.h)
endforeach()
add_custom_command(
  OUTPUT ${_pair_dir}/.stamp
  BYPRODUCTS ${_pair_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_pair_dir}
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen>
          --templates ${PROJECT_SOURCE_DIR}/templates ${_pair_args} -o ${_pair_dir} ${_pair_def}
  COMMAND ${CMAKE_COMMAND} -E touch ${_pair_dir}/.stamp
  DEPENDS eomgen ${_pair_def} ${EOM_TEMPLATE_FILES}
  COMMENT "eomgen: generating the mass-matrix / explicit pairs of tests/mech/explicit_pair.def"
  VERBATIM)
add_custom_target(eom_mech_pairs_generate DEPENDS ${_pair_dir}/.stamp)
add_library(eom_mech_pairs STATIC ${_pair_sources})
add_dependencies(eom_mech_pairs eom_mech_pairs_generate)
target_include_directories(eom_mech_pairs PUBLIC ${_pair_dir} ${PROJECT_SOURCE_DIR}/runtime)
target_compile_options(eom_mech_pairs PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_mech_pairs PUBLIC m)

add_executable(mech_explicit_pair ${_mech_dir}/test_explicit_pair.c)
target_compile_options(mech_explicit_pair PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(mech_explicit_pair PRIVATE eom_mech_support eom_mech_pairs)
target_compile_definitions(mech_explicit_pair PRIVATE MECH_HAVE_HELI_EX=1)
add_test(NAME mech_explicit_pair COMMAND mech_explicit_pair)
set_tests_properties(mech_explicit_pair PROPERTIES TIMEOUT 60)

