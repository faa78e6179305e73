# The C99 runtime (libm only). Sources are listed explicitly.
add_library(eom_runtime STATIC
  eom_errors.c
  eom_names.c
  eom_vec.c
  eom_tableau.c
  eom_erk.c
  eom_erk_kernels.c
  eom_linalg.c
  eom_implicit.c
  eom_ode.c
  eom_stability.c
  eom_symplectic.c
  eom_methods.c
  eom_sim.c
  eom_csv.c
  eom_columns.c
  eom_html.c
  eom_ellipsoid.c
  eom_difftest.c
)
target_include_directories(eom_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(eom_runtime PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_runtime PUBLIC m)
# The explicit Runge-Kutta loops run over a handful of components, on slopes the model has just
# stored one double at a time. Loop-vectorized, they load those slopes 16 bytes at a time, which
# the CPU cannot forward from its store buffer: dop853 on the double pendulum ran 20-25% slower
# with gcc -O3 and clang -O3 (bench/integrators.md). Embedders compiling the runtime themselves
# should do the same.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(eom_erk.c eom_erk_kernels.c PROPERTIES COMPILE_OPTIONS -fno-tree-loop-vectorize)
elseif(CMAKE_C_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(eom_erk.c eom_erk_kernels.c PROPERTIES COMPILE_OPTIONS -fno-vectorize)
endif()

# The command-line simulator needs the generated models (through eom_all_models).
if(TARGET eom_generated)
  add_executable(eomsim eomsim.c eomsim_progress.c)
  target_compile_options(eomsim PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(eomsim PRIVATE eom_runtime eom_generated)
  if(EOM_WEB_PAGE) # the --html page template (web/CMakeLists.txt)
    target_compile_definitions(eomsim PRIVATE EOMSIM_HTML_TEMPLATE="${EOM_WEB_PAGE}")
    add_dependencies(eomsim eom_web_page)
  endif()
endif()
