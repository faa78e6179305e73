# runtime tests: integrators (orders, stability), the simulation driver and eomsim, the diff-test
# harness against hand-written references, and every model's Jacobians against finite
# differences. Test programs are C99 under the same strict warnings as the runtime.
# The float runtime's fixed-step integrators on a hand-written oscillator (runtime/CMakeLists.txt
# builds eom_runtime_float under the strict flags with -Wfloat-conversion).
if(TARGET eom_runtime_float)
  eom_c_test(runtime_float_rk4 ${CMAKE_CURRENT_LIST_DIR}/runtime/test_float_rk4.c
             LIBS eom_runtime_float)
  target_compile_options(runtime_float_rk4 PRIVATE -Wfloat-conversion)
endif()

if(NOT TARGET eom_generated)
  message(STATUS "runtime tests need the eom_generated library; skipped")
  return()
endif()

set(_rt_dir ${CMAKE_CURRENT_LIST_DIR}/runtime)
set(_ref_dir ${CMAKE_CURRENT_LIST_DIR}/reference)

# Hand-written transcriptions of the printed equations, and the shared test helpers.
add_library(eom_runtime_test_support STATIC
  ${_ref_dir}/oscillator_ref.c
  ${_ref_dir}/tank_ref.c
  ${_rt_dir}/test_util.c)
target_include_directories(eom_runtime_test_support PUBLIC ${_ref_dir} ${_rt_dir})
target_compile_options(eom_runtime_test_support PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_runtime_test_support PUBLIC eom_runtime eom_generated)

foreach(_t difftest_models fd_jacobians order stability errors sim adaptive stability_fn tableau_file
    order_conditions stiff_set)
  add_executable(runtime_${_t} ${_rt_dir}/test_${_t}.c)
  target_compile_options(runtime_${_t} PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(runtime_${_t} PRIVATE eom_runtime_test_support)
  add_test(NAME runtime_${_t} COMMAND runtime_${_t})
endforeach()
target_link_libraries(runtime_adaptive PRIVATE eom_ode_problems)
target_link_libraries(runtime_stiff_set PRIVATE eom_ode_problems)

target_compile_definitions(runtime_tableau_file PRIVATE
  EOM_TABLEAUS_TXT="${CMAKE_SOURCE_DIR}/runtime/tableaus.txt")

# esdirk4 is L-stable: its exact stability function from tableaus.txt (eomgen stability).
if(TARGET eomgen)
  add_test(NAME runtime_esdirk4_l_stable COMMAND eomgen stability --method esdirk4)
  set_tests_properties(runtime_esdirk4_l_stable PROPERTIES PASS_REGULAR_EXPRESSION
    "every pole in Re z > 0: yes\n  A-stable: yes\n  L-stable: yes")
endif()

# eomsim from the outside: exit status, CSV on stdout, one plain line on stderr on failure.
if(TARGET eomsim)
  function(eom_cli_test name rc)
    cmake_parse_arguments(_c "" "STDOUT;STDERR;STDOUT_FILE" "ARGS" ${ARGN})
    list(JOIN _c_ARGS "|" _joined)
    set(_defs -DEXE=$<TARGET_FILE:eomsim> "-DARGS=${_joined}" -DEXPECT_RC=${rc})
    if(DEFINED _c_STDOUT)
      list(APPEND _defs "-DSTDOUT_RE=${_c_STDOUT}")
    endif()
    if(DEFINED _c_STDOUT_FILE)
      list(APPEND _defs "-DSTDOUT_FILE=${_c_STDOUT_FILE}")
    endif()
    if(DEFINED _c_STDERR)
      list(APPEND _defs "-DSTDERR_RE=${_c_STDERR}")
    endif()
    add_test(NAME runtime_eomsim_${name}
             COMMAND ${CMAKE_COMMAND} ${_defs} -P ${_rt_dir}/expect_cli.cmake)
  endfunction()

  eom_cli_test(list 0 ARGS --list STDOUT "(^|\n)oscillator .*\ntank ")
  eom_cli_test(help 0 ARGS --help STDOUT "^usage: eomsim NAME.*symplectic-euler.*dopri5.*radau5.*--rtol")
  # One RK4 step from (1, 0) with h = 0.1: y = 1 - h^2/2 + h^4/24 = 0.99500416666..., v = -(h - h^3/6).
  eom_cli_test(csv 0 ARGS oscillator --h 0.1 --t-end 0.1
               STDOUT "^t,y,v,energy\n0,1,0,0\\.5\n0\\.1[0-9]*,0\\.9950041666666[0-9]*,-0\\.09983333333333[0-9]*,")
  # w0 = 2 from (0, 2): y = sin(2t); at t = 1, sin 2 = 0.909297426825681695...
  eom_cli_test(overrides 0 ARGS oscillator --set w0=2 --x0 y=0 --x0 v=2 --h 0.001 --t-end 1 --every 1000
               STDOUT "^t,y,v,energy\n0,0,2,2\n1,0\\.9092974268[0-9]*,")
  # Symplectic Euler at exactly h w0 = 2: (y, v) = (-1)^n (1 + 2n, 2n), the Jordan-block growth.
  eom_cli_test(symplectic_two 0 ARGS oscillator --method symplectic-euler --h 2 --t-end 6
               STDOUT "\n2,-3,-2,[^\n]*\n4,5,4,[^\n]*\n6,-7,-6,")
  eom_cli_test(tank_inputs 0 ARGS tank --u w1=0 --u w3=0 --set G=0 --h 0.5 --t-end 1
               STDOUT "^t,h,T,Tc,outflow,heat\n0,1,340,300,2,0\n")
  eom_cli_test(unknown_model 2 ARGS nosuch STDERR "unknown model nosuch")
  eom_cli_test(no_model 2 ARGS --h 0.1 STDERR "no model name")
  eom_cli_test(unknown_option 2 ARGS oscillator --bogus STDERR "unknown option --bogus")
  eom_cli_test(missing_value 2 ARGS oscillator --h STDERR "missing value after --h")
  eom_cli_test(bad_method 2 ARGS oscillator --method rk5 STDERR "unknown method rk5")
  eom_cli_test(bad_step 2 ARGS oscillator --h 0 STDERR "--h needs a positive number")
  eom_cli_test(bad_number 2 ARGS oscillator --set w0=fast STDERR "bad number 'fast' for w0")
  eom_cli_test(unknown_param 2 ARGS tank --set foo=1 STDERR "no parameter 'foo'.*rho_c")
  eom_cli_test(unknown_state 2 ARGS tank --x0 q=1 STDERR "no state 'q'")
  eom_cli_test(unknown_input 2 ARGS oscillator --u w1=1 STDERR "no input 'w1'")
  eom_cli_test(method_model 2 ARGS tank --method symplectic-euler STDERR "second-order")
  eom_cli_test(integration_error 1 ARGS tank --x0 h=-1 STDERR "non-finite")
  # Adaptive methods: samples at t0 + k h from dense output; cos 1 = 0.5403023058681398,
  # -sin 2 = -0.9092974268256817 (9 digits at rtol 1e-11).
  eom_cli_test(dopri5 0 ARGS oscillator --method dopri5 --rtol 1e-11 --atol 1e-13 --h 1 --t-end 2
               STDOUT "^t,y,v,energy
0,1,0,0\.5
1,0\.54030230[5-6][0-9]*,-0\.84147098[0-9]*,[^
]*
2,-0\.416146836[0-9]*,-0\.909297426[0-9]*,")
  eom_cli_test(dop853 0 ARGS oscillator --method dop853 --rtol 1e-11 --atol 1e-13 --h 1 --t-end 2
               STDOUT "^t,y,v,energy
0,1,0,0\.5
1,0\.54030230[5-6][0-9]*,-0\.84147098[0-9]*,[^
]*
2,-0\.416146836[0-9]*,-0\.909297426[0-9]*,")
  eom_cli_test(radau5 0 ARGS oscillator --method radau5 --rtol 1e-10 --atol 1e-12 --h 0.5 --t-end 1
               STDOUT "
1,0\.5403023[0-9]*,-0\.8414709[0-9]*,")
  eom_cli_test(sdirk4 0 ARGS oscillator --method sdirk4 --rtol 1e-9 --atol 1e-12 --h 1 --t-end 1
               STDOUT "
1,0\.5403023[0-9]*,-0\.8414709[0-9]*,")
  # Implicit Euler at h = 1: one step from (1, 0) gives (1, -1) / 2.
  eom_cli_test(implicit_euler 0 ARGS oscillator --method implicit-euler --h 1 --t-end 1
               STDOUT "
1,0\.5,-0\.5,")
  eom_cli_test(bad_rtol 2 ARGS oscillator --method dopri5 --rtol 0 STDERR "--rtol needs a positive number")
  eom_cli_test(adaptive_error 1 ARGS tank --method radau5 --x0 h=-1 STDERR "non-finite")
  eom_cli_test(no_model_names 2 ARGS --h 0.1 STDERR "name one of oscillator, tank, ")

  # Numbers are whole, finite, plain decimals.
  eom_cli_test(number_hex 2 ARGS oscillator --h 0x10 STDERR "--h needs a positive number, got 0x10 ")
  eom_cli_test(number_inf 2 ARGS oscillator --t-end inf STDERR "--t-end needs a number, got inf ")
  eom_cli_test(number_nan 2 ARGS oscillator --t0 nan STDERR "--t0 needs a number, got nan ")
  eom_cli_test(number_junk 2 ARGS oscillator --h 0.1s STDERR "--h needs a positive number, got 0\\.1s ")
  eom_cli_test(number_space 2 ARGS oscillator --h " 0.1" STDERR "--h needs a positive number, got  0\\.1 ")
  eom_cli_test(number_overflow 2 ARGS oscillator --t-end 1e400 STDERR "--t-end needs a number, got 1e400 ")
  eom_cli_test(number_underflow 2 ARGS oscillator --h 1e-400 STDERR "--h needs a positive number, got 1e-400 ")
  eom_cli_test(number_exponent 2 ARGS oscillator --h 1e STDERR "--h needs a positive number, got 1e ")
  eom_cli_test(number_empty 2 ARGS oscillator --set w0= STDERR "bad number '' for w0")
  eom_cli_test(number_hex_float 2 ARGS oscillator --x0 y=0x1p3 STDERR "bad number '0x1p3' for y")
  eom_cli_test(number_every 2 ARGS oscillator --every 1e3 STDERR "--every needs a positive integer, got 1e3 ")
  eom_cli_test(number_every_sign 2 ARGS oscillator --every +5 STDERR "--every needs a positive integer, got \\+5 ")
  # Accepted spellings: .5, 1E0, 0e0, +1.0 (rk4 from (1, 0): y(0.5) = 1 - 1/8 + 1/384).
  eom_cli_test(number_forms 0 ARGS oscillator --h .5 --t-end 1E0 --t0 0e0 --set w0=+1.0
               STDOUT "^t,y,v,energy\n0,1,0,0\\.5\n0\\.5,0\\.87760416666666[0-9]*,[^\n]*\n1,[^\n]*\n$")

  # --rtol has a floor of 100 eps = 2.22e-14; just above it dopri5 still works (cos 1 to 11 digits).
  eom_cli_test(rtol_floor 2 ARGS oscillator --method dopri5 --rtol 1e-300
               STDERR "^eomsim: --rtol 1e-300 is below 2\\.2e-14 \\(100 times the double precision epsilon\\)")
  eom_cli_test(rtol_floor_edge 2 ARGS oscillator --method dopri5 --rtol 2.2e-14 STDERR "is below 2\\.2e-14")
  eom_cli_test(rtol_above_floor 0 ARGS oscillator --method dopri5 --rtol 2.3e-14 --atol 1e-16 --h 1 --t-end 1
               STDOUT "\n1,0\\.54030230586[0-9]*,-0\\.84147098480[0-9]*,")

  # --stats: an explicit Runge-Kutta step calls the rhs once per stage (Euler 1, midpoint 2,
  # Heun 3, RK4 4; symplectic Euler 1), --every does not change the steps, and the last partial
  # step counts (h = 0.3 to 1: 0.3, 0.6, 0.9, 1).
  foreach(_m euler:1 midpoint:2 heun3:3 rk4:4 symplectic-euler:1)
    string(REPLACE ":" ";" _m "${_m}")
    list(GET _m 0 _name)
    list(GET _m 1 _stages)
    math(EXPR _rhs "100 * ${_stages}")
    eom_cli_test(stats_${_name} 0 ARGS oscillator --method ${_name} --h 0.01 --t-end 1 --every 7 --stats
                 STDERR "^eomsim: stats: steps=100 rejected=0 rhs_calls=${_rhs} jac_calls=0 lu_count=0 newton_iters=0 newton_failures=0 wall_time=[0-9.e+-]+s\n$")
  endforeach()
  eom_cli_test(stats_partial_step 0 ARGS oscillator --h 0.3 --t-end 1 --stats
               STDERR "^eomsim: stats: steps=4 rejected=0 rhs_calls=16 ")
  # An implicit method evaluates a Jacobian, factors a Newton matrix and iterates.
  eom_cli_test(stats_implicit 0 ARGS oscillator --method implicit-euler --h 0.1 --t-end 1 --stats
               STDERR "^eomsim: stats: steps=10 rejected=0 rhs_calls=[1-9][0-9]* jac_calls=[1-9][0-9]* lu_count=[1-9][0-9]* newton_iters=[1-9][0-9]* newton_failures=0 wall_time=[0-9.e+-]+s\n$")
  eom_cli_test(stats_on_failure 1 ARGS tank --x0 h=-1 --stats
               STDERR "^eomsim: stats: steps=0 [^\n]*\neomsim: outputs of tank failed at t = 0: ")

  # Writing to a full device fails, --list and --help too (short output: only at the final flush).
  eom_cli_test(list_full 1 ARGS --list STDOUT_FILE /dev/full STDERR "writing to stdout failed: No space left on device")
  eom_cli_test(help_full 1 ARGS --help STDOUT_FILE /dev/full STDERR "writing to stdout failed: No space left on device")
  eom_cli_test(csv_full 1 ARGS oscillator STDOUT_FILE /dev/full STDERR "writing output failed at t = ")
  eom_cli_test(csv_full_short 1 ARGS oscillator --t-end 0.01 STDOUT_FILE /dev/full
               STDERR "writing to stdout failed: No space left on device")

  # The growth check (eom_sim.h). rk4 at h w0 = 10, past its limit 2.83 on the imaginary axis;
  # explicit Euler at h = 0.3, |1 + 0.3 j| = 1.044 per step on a bounded solution; w0 = 1e4 from
  # (1, 0), whose max-norm grows 1e4 times in truth (v = -w0 sin(w0 t)), resolved by h w0 = 0.1;
  # rk4 at h w0 = 0.25, stable, no growth.
  eom_cli_test(growth_rk4 0 ARGS oscillator --set w0=100 --h 0.1 --t-end 1
               STDERR "^eomsim: warning: rk4 with h = 0\\.1 does not resolve oscillator: by t = [^\n]*\n$")
  eom_cli_test(growth_euler 0 ARGS oscillator --method euler --h 0.3 --t-end 100 --every 1000
               STDERR "^eomsim: warning: euler with h = 0\\.3 does not resolve oscillator: ")
  eom_cli_test(growth_resolved 0 ARGS oscillator --set w0=1e4 --h 1e-5 --t-end 1e-3 --every 100
               STDOUT "\n0\\.001,[^\n]*\n$")
  eom_cli_test(growth_none 0 ARGS oscillator --h 0.25 --t-end 100 --every 100)
  # Growth into overflow: the warning, then the error, exit 1.
  eom_cli_test(nonfinite 1 ARGS oscillator --set w0=1000 --h 0.1 --t-end 10
               STDERR "^eomsim: warning: rk4 [^\n]*\neomsim: [^\n]*non-finite")

  # --atol x=A: the names and values it accepts (its effect: runtime_eomsim_atol).
  eom_cli_test(atol_unknown_state 2 ARGS oscillator --method dopri5 --atol q=1e-3 STDERR "no state 'q' \\(states: y, v\\)")
  eom_cli_test(atol_nonpositive 2 ARGS oscillator --method dopri5 --atol y=0 STDERR "absolute tolerance of 'y' must be positive")
  eom_cli_test(atol_bad 2 ARGS oscillator --atol 1e-9x STDERR "--atol needs a positive number or state=number, got 1e-9x")
  eom_cli_test(atol_bad_value 2 ARGS oscillator --atol y=abc STDERR "bad number 'abc' for y")

  # Stop events on y = cos t, v = -sin t: y falls through 0 at pi/2 = 1.5707963267948966 and rises
  # through it at 3 pi/2 = 4.71238898038469; v rises through 0.5 at 7 pi/6 = 3.6651914291880923.
  # The crossing is located on the dense output to ulps, so the time is as good as the solution:
  # 9 digits at rtol 1e-10. The last row is the event's, after the grid samples before it.
  eom_cli_test(stop_below 0 ARGS oscillator --method dopri5 --rtol 1e-10 --atol 1e-12 --h 0.5 --t-end 10
               --stop-below y=0 --stats
               STDOUT "\n1\\.5,[^\n]*\n1\\.57079632[67][0-9]*,-?[0-9.e-]*,-0\\.99999999[0-9]*,[^\n]*\n$"
               STDERR "^eomsim: stats: stop y below 0 at t=1\\.57079632[67][0-9]*\neomsim: stats: steps=")
  # Above: the falling crossing at pi/2 is not one; the rising one at 3 pi/2 is.
  eom_cli_test(stop_above 0 ARGS oscillator --method dop853 --rtol 1e-11 --atol 1e-13 --h 1 --t-end 10
               --stop-above y=0
               STDOUT "\n4,[^\n]*\n4\\.712388980[34][0-9]*,[^\n]*\n$")
  eom_cli_test(stop_above_speed 0 ARGS oscillator --method dopri5 --rtol 1e-10 --atol 1e-12 --h 0.5 --t-end 10
               --stop-above v=0.5
               STDOUT "\n3\\.5,[^\n]*\n3\\.66519142[89][0-9]*,-0\\.866025[0-9]*,0\\.5[0-9]*,[^\n]*\n$")
  # Two stops: the first crossing ends the run (v falls through -0.5 at pi/6 = 0.5235987755982988,
  # before y reaches 0).
  eom_cli_test(stop_first 0 ARGS oscillator --method dopri5 --rtol 1e-10 --atol 1e-12 --h 0.5 --t-end 10
               --stop-below y=0 --stop-below v=-0.5 --stats
               STDERR "^eomsim: stats: stop v below -0\\.5 at t=0\\.52359877[0-9]*\n")
  # No crossing (|y| <= 1; the energy 1/2 is conserved): the run ends at t-end.
  eom_cli_test(stop_none 0 ARGS oscillator --method dopri5 --h 0.5 --t-end 10 --stop-below y=-2
               --stop-above energy=1 --stats
               STDOUT "\n9\\.5,[^\n]*\n10,[^\n]*\n$" STDERR "^eomsim: stats: steps=[^\n]*\n$")
  eom_cli_test(stop_fixed_step 2 ARGS oscillator --method rk4 --stop-below y=0
               STDERR "stop events need an adaptive method \\(dopri5, dop853, \\.\\.\\.\\), not rk4")
  eom_cli_test(stop_unknown 2 ARGS oscillator --method dopri5 --stop-above q=0
               STDERR "no state or output 'q' \\(states: y, v; outputs: energy\\)")
  eom_cli_test(stop_bad_number 2 ARGS oscillator --method dopri5 --stop-below y=low STDERR "bad number 'low' for y")
  eom_cli_test(stop_no_value 2 ARGS oscillator --method dopri5 --stop-below y STDERR "expected name=value, got 'y'")
  eom_cli_test(stop_missing 2 ARGS oscillator --method dopri5 --stop-above STDERR "missing value after --stop-above")

  # Every `$ eomsim` example of docs/runtime.md prints what the page shows.
  add_test(NAME runtime_eomsim_doc_examples
           COMMAND bash ${_rt_dir}/doc_examples_test.sh $<TARGET_FILE:eomsim> ${CMAKE_SOURCE_DIR}/docs/runtime.md)

  # scripts/eomsim-def: a user's own model file, from a temporary directory outside the tree.
  add_test(NAME runtime_eomsim_def
           COMMAND bash ${_rt_dir}/eomsim_def_test.sh ${CMAKE_SOURCE_DIR}/scripts/eomsim-def $<TARGET_FILE:eomgen>)
  add_test(NAME runtime_eomsim_atol
           COMMAND bash ${_rt_dir}/eomsim_atol_test.sh ${CMAKE_SOURCE_DIR}/scripts/eomsim-def $<TARGET_FILE:eomgen>
                   ${CMAKE_CURRENT_BINARY_DIR}/eomsim-def-cache)
  # eomgen leaks CLN's static allocations by design (scripts/run-tests.sh).
  set_tests_properties(runtime_eomsim_def runtime_eomsim_atol PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endif()
