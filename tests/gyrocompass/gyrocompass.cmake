# Hand-written reference for the two-gyro Anschuetz compass (tests/gyrocompass/, see
# docs/gyrocompass.md): the paper's Lagrangian differentiated by hyper-dual numbers, the
# Routh-reduced equations, the linearization, the printed eqs (2), (22) and the numbers of
# sections 3.1.3 and 3.2.3. C99 under the strict warnings, libm only; nothing here uses the
# generator; the tests take the RK4 step of tests/kane/kane_check.h. Included from
# tests/CMakeLists.txt.
set(_gyro_dir ${CMAKE_CURRENT_LIST_DIR})

add_library(eom_gyro_ref STATIC
  ${_gyro_dir}/gyro_ref.c
  ${_gyro_dir}/gyro_printed.c
  ${_gyro_dir}/gyro_linalg.c)
target_include_directories(eom_gyro_ref PUBLIC ${_gyro_dir})
target_compile_options(eom_gyro_ref PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_gyro_ref PUBLIC eom_mech_solve m)

# gyro_ref: symmetry, energy and Jacobi integral, Routh by two routes, linearization against
# differences, eqs (2) and (22) entry by entry. gyro_paper: polynomials and roots of (14)-(20),
# (31)-(35) against the printed values at the printed precision.
foreach(_t ref paper)
  eom_c_test(gyro_${_t} ${_gyro_dir}/test_gyro_${_t}.c LIBS eom_gyro_ref eom_kane_refs)
endforeach()

# The emitted model gyrocompass against the reference (test_gyro_generated.c), once models.def
# has it (docs/gyrocompass.md has the draft), and scripts/gyrocompass-settling.sh against the
# reference equilibrium (settling_test.sh).
if(TARGET eom_generated AND "gyrocompass" IN_LIST EOM_MODEL_NAMES)
  eom_c_test(gyro_generated ${_gyro_dir}/test_gyro_generated.c LIBS eom_gyro_ref eom_kane_refs eom_generated)
  add_executable(gyro_equilibrium ${_gyro_dir}/gyro_equilibrium.c)
  target_compile_options(gyro_equilibrium PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(gyro_equilibrium PRIVATE eom_gyro_ref)
  # eomgen linearize's polynomial, eigenvalues and verdicts against the reference and the paper
  add_executable(gyro_linearize ${_gyro_dir}/test_gyro_linearize.c)
  target_compile_options(gyro_linearize PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(gyro_linearize PRIVATE eom_gyro_ref)
  add_test(NAME gyro_linearize
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            bash ${_gyro_dir}/linearize_test.sh $<TARGET_FILE:eomgen> ${EOM_MODELS_DEF} $<TARGET_FILE:gyro_linearize>)
  set_tests_properties(gyro_linearize PROPERTIES TIMEOUT 120)
  if(TARGET eomsim)
    add_test(NAME gyro_settling
      COMMAND bash ${_gyro_dir}/settling_test.sh ${PROJECT_SOURCE_DIR}/scripts/gyrocompass-settling.sh
              $<TARGET_FILE:eomsim> $<TARGET_FILE:gyro_equilibrium>)
    set_tests_properties(gyro_settling PROPERTIES TIMEOUT 300)
  endif()
endif()
