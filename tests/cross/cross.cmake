# The Cortex-M4F target (docs/embedded.md): every emitted model and the runtime's fixed-step
# integrators cross-compiled with -Werror, the guard macro EOM_NO_DESCRIPTOR, and a simulation
# run under QEMU against the same program on the host. The scripts exit 77 where the cross tools
# are missing (a skip on a developer machine); scripts/run-tests.sh installs them and sets
# EOM_CROSS_REQUIRED=1, which makes a missing tool a failure.
set(_cross_dir ${CMAKE_CURRENT_SOURCE_DIR}/cross)
set(_cross_work ${CMAKE_CURRENT_BINARY_DIR}/cross)
set(_cross_runtime ${PROJECT_SOURCE_DIR}/runtime)

# eom_cross_test(NAME SCRIPT ARGS...): a cross test run by sh, skipped on exit code 77.
function(eom_cross_test NAME SCRIPT)
  add_test(NAME ${NAME} COMMAND sh ${_cross_dir}/${SCRIPT} ${ARGN})
  set_tests_properties(${NAME} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endfunction()

# The real types the cross tests cover; the models in float come from eomgen --real float into
# their own directory, by the fixture test cross_generate_float.
set(EOM_CROSS_REALS double)
set(_cross_gen_double ${EOM_GENERATED_DIR})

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
endforeach()

# The guard macro: on the host always, on the Cortex-M4F under QEMU where the tools are.
add_test(NAME embedded_no_descriptor_host
         COMMAND sh ${_cross_dir}/no_descriptor.sh host ${EOM_GENERATED_DIR} ${_cross_runtime}
                 ${_cross_work}/no_descriptor_host ${CMAKE_C_COMPILER})
set_tests_properties(embedded_no_descriptor_host PROPERTIES TIMEOUT 60)
eom_cross_test(cross_m4f_no_descriptor no_descriptor.sh m4f ${EOM_GENERATED_DIR} ${_cross_runtime}
               ${_cross_work}/no_descriptor_m4f)
