# Moving base frame tests (all named moving_*): turning and accelerating bases against inertial
# models with the base's motion as a frame factor of t, a constant base acceleration against
# shifted gravity (test_moving_pairs.c), and the bead on a turning hoop against its analytic
# equation and Jacobi integral (test_hoop.c). Uses mech.cmake's mech_generated_library.
if(NOT COMMAND mech_generated_library)
  message(STATUS "moving tests need tests/mech.cmake's generated libraries; skipped")
  return()
endif()

set(_moving_dir ${CMAKE_CURRENT_LIST_DIR})

mech_generated_library(eom_moving_pairs ${_moving_dir}/moving.def WITH_REGISTRY)
eom_c_test(moving_pairs ${_moving_dir}/test_moving_pairs.c LIBS eom_mech_support eom_moving_pairs)

mech_generated_library(eom_moving_hoop ${_moving_dir}/hoop.def)
eom_c_test(moving_hoop ${_moving_dir}/test_hoop.c LIBS eom_mech_support eom_moving_hoop)
