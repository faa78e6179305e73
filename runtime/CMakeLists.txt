# The C99 runtime (libm only). Its sources, listed explicitly, in this one list.
set(EOM_RUNTIME_SOURCES
  eom_errors.c
  eom_names.c
  eom_vec.c
  eom_tableau.c
  eom_tableau_check.c
  eom_erk.c
  eom_erk_kernels.c
  eom_erk_pair.c
  eom_dopri5.c
  eom_dop853.c
  eom_verner.c
  eom_symplectic.c
  eom_linalg.c
  eom_newton.c
  eom_dirk.c
  eom_radau5.c
  eom_methods.c
  eom_ode.c
  eom_stability.c
  eom_sim.c
  eom_csv.c
  eom_columns.c
  eom_html.c
  eom_ellipsoid.c
  eom_difftest.c
)
add_library(eom_runtime STATIC ${EOM_RUNTIME_SOURCES})
target_include_directories(eom_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_compile_options(eom_runtime PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_runtime PUBLIC m)
# The explicit Runge-Kutta loops run over a handful of components, on slopes the model has just
# stored one double at a time. Loop-vectorized, they load those slopes 16 bytes at a time, which
# the CPU cannot forward from its store buffer: dop853 on the double pendulum ran 20-25% slower
# with gcc -O3 and clang -O3 (bench/integrators.md). Embedders compiling the runtime themselves
# should do the same.
set(EOM_ERK_LOOP_SOURCES eom_erk.c eom_erk_kernels.c eom_erk_pair.c eom_dopri5.c eom_dop853.c eom_verner.c)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${EOM_ERK_LOOP_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-tree-loop-vectorize)
elseif(CMAKE_C_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(${EOM_ERK_LOOP_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-vectorize)
endif()

# The runtime in float (eom_config.h: -DEOM_REAL_IS_FLOAT), for the float tests, under the strict
# flags plus -Wfloat-conversion: no double literal or double function in it. The diff-test harness
# stays out: it compares emitted functions with double references at double tolerances. The float
# build needs the model descriptor in eom_real (eom_model.h including eom_config.h).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/eom_model.h _eom_model_h)
if(_eom_model_h MATCHES "#include \"eom_config.h\"")
  set(EOM_RUNTIME_FLOAT_SOURCES ${EOM_RUNTIME_SOURCES})
  list(REMOVE_ITEM EOM_RUNTIME_FLOAT_SOURCES eom_difftest.c)
  add_library(eom_runtime_float STATIC ${EOM_RUNTIME_FLOAT_SOURCES})
  target_include_directories(eom_runtime_float PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
  target_compile_definitions(eom_runtime_float PUBLIC EOM_REAL_IS_FLOAT)
  target_compile_options(eom_runtime_float PRIVATE ${EOM_STRICT_C_FLAGS} -Wfloat-conversion)
  set_target_properties(eom_runtime_float PROPERTIES C_EXTENSIONS OFF)
  target_link_libraries(eom_runtime_float PUBLIC m)
else()
  message(STATUS "eom_model.h is double-only: the float runtime and its tests are skipped")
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
