# ctest suite. Each area keeps its own file so that they can change independently.

# Reference ODE problems shared by the runtime tests and bench/integrators.c.
add_library(eom_ode_problems STATIC ${CMAKE_CURRENT_SOURCE_DIR}/problems/ode_problems.c)
target_include_directories(eom_ode_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/problems)
target_compile_options(eom_ode_problems PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_ode_problems PUBLIC eom_runtime m)

# A strict C99 test program NAME from SOURCE, linked with LIBS, run as the ctest TEST (default
# NAME) with a 60 s timeout.
function(eom_c_test NAME SOURCE)
  cmake_parse_arguments(ARG "" "TEST" "LIBS" ${ARGN})
  if(NOT ARG_TEST)
    set(ARG_TEST ${NAME})
  endif()
  add_executable(${NAME} ${SOURCE})
  target_compile_options(${NAME} PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(${NAME} PRIVATE ${ARG_LIBS})
  add_test(NAME ${ARG_TEST} COMMAND ${NAME})
  set_tests_properties(${ARG_TEST} PROPERTIES TIMEOUT 60)
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/generator.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/runtime.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/plots.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/mech.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/moving/moving.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/catalogue.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gen/expect_check.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/textbook.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/kane/kane_refs.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/polaris/polaris_refs.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/linearize/linearize.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/routh/routh.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gyrocompass/gyrocompass.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/web.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/float.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cross/cross.cmake)
