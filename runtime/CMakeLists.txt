# The C99 runtime (libm only). Sources are listed explicitly.
add_library(eom_runtime STATIC
  eom_errors.c
  eom_names.c
  eom_vec.c
  eom_tableau.c
  eom_erk.c
  eom_linalg.c
  eom_implicit.c
  eom_ode.c
  eom_stability.c
  eom_symplectic.c
  eom_methods.c
  eom_sim.c
  eom_csv.c
  eom_difftest.c
)
target_include_directories(eom_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(eom_runtime PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_runtime PUBLIC m)

# The command-line simulator needs the generated models (through eom_all_models).
if(TARGET eom_generated)
  add_executable(eomsim eomsim.c)
  target_compile_options(eomsim PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(eomsim PRIVATE eom_runtime eom_generated)
endif()
