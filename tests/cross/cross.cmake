# The Cortex-M4F target (docs/embedded.md): every emitted model and the runtime's fixed-step
# integrators cross-compiled with -Werror, the guard macro EOM_NO_DESCRIPTOR, and a simulation
# run under QEMU against the same program on the host. The scripts exit 77 where the cross tools
# are missing (a skip on a developer machine); scripts/run-tests.sh installs them and sets
# EOM_CROSS_REQUIRED=1, which makes a missing tool a failure.
set(_cross_dir ${CMAKE_CURRENT_SOURCE_DIR}/cross)
set(_cross_work ${CMAKE_CURRENT_BINARY_DIR}/cross)
file(MAKE_DIRECTORY ${_cross_work})  # eomgen -o creates only the last directory of its path
set(_cross_runtime ${PROJECT_SOURCE_DIR}/runtime)

# eom_cross_test(NAME SCRIPT ARGS...): a cross test run by sh, skipped on exit code 77.
# Tests in float need the float models (FIXTURES_REQUIRED cross_float).
function(eom_cross_test NAME SCRIPT)
  add_test(NAME ${NAME} COMMAND sh ${_cross_dir}/${SCRIPT} ${ARGN})
  set_tests_properties(${NAME} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
  if(NAME MATCHES "_float$")
    set_tests_properties(${NAME} PROPERTIES FIXTURES_REQUIRED cross_float)
  endif()
endfunction()

# The real types the cross tests cover. The models in double are the build's; those in float come
# from eomgen --real float into a directory of their own, written by the fixture test
# cross_generate_float (with a derivation cache, so that a second run only checks the stamps).
set(EOM_CROSS_REALS double float)
set(_cross_gen_double ${EOM_GENERATED_DIR})
set(_cross_gen_float ${_cross_work}/generated_float)
add_test(NAME cross_generate_float
         COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen> --real float
                 --templates ${PROJECT_SOURCE_DIR}/templates --cache-dir ${_cross_work}/eomgen-cache-float
                 -o ${_cross_gen_float} ${EOM_MODELS_DEF})
set_tests_properties(cross_generate_float PROPERTIES FIXTURES_SETUP cross_float TIMEOUT 600)

add_executable(compare_runs ${_cross_dir}/compare_runs.c)
target_compile_options(compare_runs PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(compare_runs PRIVATE m)

foreach(_real IN LISTS EOM_CROSS_REALS)
  set(_gen ${_cross_gen_${_real}})
  foreach(_name IN LISTS EOM_MODEL_NAMES)
    eom_cross_test(cross_m4f_model_${_name}_${_real} cross_compile.sh ${_real} ${_cross_work}/models_${_real}
                   ${_gen}:${_cross_runtime} --guard ${_gen}/${_name}.c)
  endforeach()
  eom_cross_test(cross_m4f_runtime_fixed_step_${_real} cross_compile.sh ${_real} ${_cross_work}/runtime_${_real}
                 ${_cross_runtime} --fixed-step ${_cross_runtime})
  eom_cross_test(cross_m4f_qemu_double_pendulum_${_real} cross_run.sh ${_real} ${_gen} ${_cross_gen_double}
                 ${_cross_runtime} ${_cross_work}/run_${_real} ${CMAKE_C_COMPILER} $<TARGET_FILE:compare_runs>)
  # The guard macro: on the host (needing no cross tool, the script never skips it), and on the
  # Cortex-M4F under QEMU.
  eom_cross_test(embedded_no_descriptor_host_${_real} no_descriptor.sh host ${_real} ${_gen} ${_cross_runtime}
                 ${_cross_work}/no_descriptor_host_${_real} ${CMAKE_C_COMPILER})
  eom_cross_test(cross_m4f_no_descriptor_${_real} no_descriptor.sh m4f ${_real} ${_gen} ${_cross_runtime}
                 ${_cross_work}/no_descriptor_m4f_${_real})
endforeach()
