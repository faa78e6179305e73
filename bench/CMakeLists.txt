# benchmarks (not tests)

# Work-precision benchmark of the runtime's integrators against SUNDIALS (CVODE, ARKODE) and GSL
# odeiv2 (bench/integrators.md). Optional: built only when both are found.
find_path(EOM_SUNDIALS_INCLUDE cvode/cvode.h)
find_library(EOM_SUNDIALS_CVODE sundials_cvode)
find_library(EOM_SUNDIALS_ARKODE sundials_arkode)
find_library(EOM_SUNDIALS_NVECSERIAL sundials_nvecserial)
find_path(EOM_GSL_INCLUDE gsl/gsl_odeiv2.h)
find_library(EOM_GSL gsl)
find_library(EOM_GSLCBLAS gslcblas)
if(TARGET eom_generated AND EOM_SUNDIALS_INCLUDE AND EOM_SUNDIALS_CVODE AND EOM_SUNDIALS_ARKODE
   AND EOM_SUNDIALS_NVECSERIAL AND EOM_GSL_INCLUDE AND EOM_GSL AND EOM_GSLCBLAS)
  add_executable(bench_integrators integrators.c)
  target_include_directories(bench_integrators PRIVATE ${EOM_SUNDIALS_INCLUDE} ${EOM_GSL_INCLUDE})
  target_compile_options(bench_integrators PRIVATE -Wall -Wextra)
  target_link_libraries(bench_integrators PRIVATE eom_runtime eom_generated eom_ode_problems
    ${EOM_SUNDIALS_CVODE} ${EOM_SUNDIALS_ARKODE} ${EOM_SUNDIALS_NVECSERIAL}
    ${EOM_GSL} ${EOM_GSLCBLAS} m)
else()
  message(STATUS "bench_integrators needs SUNDIALS (cvode, arkode, nvecserial) and GSL; not built "
                 "(bench/setup.sh installs them)")
endif()

# Work-precision of the implicit methods on the Test Set's stiff problems (runtime only;
# bench/integrators.md).
if(TARGET eom_ode_problems)
  add_executable(bench_integrators_stiff integrators_stiff.c)
  target_compile_options(bench_integrators_stiff PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(bench_integrators_stiff PRIVATE eom_runtime eom_ode_problems m)
endif()

# The two forms of the emitted LDL^T factorization, for bench/ldlt_bench.sh (bench/ldlt.md).
add_executable(bench_ldlt_forms ldlt_forms.cpp ${PROJECT_SOURCE_DIR}/gen/emit/ldlt.cpp ${PROJECT_SOURCE_DIR}/gen/emit/print_context.cpp)
target_include_directories(bench_ldlt_forms PRIVATE ${PROJECT_SOURCE_DIR}/gen)
target_compile_options(bench_ldlt_forms PRIVATE -Wall -Wextra)
