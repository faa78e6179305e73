# The CMake package (docs/package.md). In this build, examples/controller's program through
# eomgen_add_models with the in-tree generator target; then (package_test.sh) the installed
# package in a temporary prefix, the example against it and through add_subdirectory, and the
# installed eomgen and eomsim-def on their own.
set(_pkg_example ${PROJECT_SOURCE_DIR}/examples/controller)
add_executable(package_controller ${_pkg_example}/controller.c)
target_compile_options(package_controller PRIVATE ${EOM_STRICT_C_FLAGS})
eomgen_add_models(TARGET package_controller MODELS ${_pkg_example}/cartpole.def)
# From 0.3 rad the regulator brings the cart-pole to rest; from 1.2 rad the actuator's 10 N
# cannot: holding the pole there takes a cart acceleration of g tan(1.2) = 25 m/s^2, while
# 10 N gives at most 10/(mc + mp) = 9.1 m/s^2. The program must say so and exit 1.
add_test(NAME package_controller_settles COMMAND package_controller)
set_tests_properties(package_controller_settles PROPERTIES PASS_REGULAR_EXPRESSION "\nsettled\n")
add_test(NAME package_controller_falls
         COMMAND bash -c "\"$0\" 1.2; rc=$?; [ $rc -eq 1 ] || { echo \"exit status $rc\"; exit 1; }" $<TARGET_FILE:package_controller>)
set_tests_properties(package_controller_falls PROPERTIES PASS_REGULAR_EXPRESSION "\ndid not settle\n"
                     FAIL_REGULAR_EXPRESSION "exit status")

# The same in float: the model emitted with --real float, the float runtime.
if(TARGET eomgen::runtime_float)
  add_executable(package_controller_float ${_pkg_example}/controller.c)
  target_compile_options(package_controller_float PRIVATE ${EOM_STRICT_C_FLAGS} -Wfloat-conversion)
  eomgen_add_models(TARGET package_controller_float MODELS ${_pkg_example}/cartpole.def REAL float)
  add_test(NAME package_controller_float_settles COMMAND package_controller_float)
  set_tests_properties(package_controller_float_settles PROPERTIES PASS_REGULAR_EXPRESSION
                       "cartpole \\(float\\).*\nsettled\n")
endif()

# The sanitizer build's libraries need the sanitizer runtime in whatever links them.
set(_pkg_flags "")
if(EOM_SANITIZE)
  set(_pkg_flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
add_test(NAME package_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/package-test ${CMAKE_GENERATOR} ${CMAKE_C_COMPILER} "${_pkg_flags}")
set_tests_properties(package_install PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "package: all checks passed"
                     RUN_SERIAL FALSE)
