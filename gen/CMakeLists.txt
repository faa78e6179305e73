# The generator: C++17 on GiNaC and CLN (symbolics; the expect checks' high-precision numerics are CLN's).
add_executable(eomgen
  main.cpp
  lexer.cpp
  parser.cpp
  scope.cpp
  functions.cpp
  ode_model.cpp
  chain.cpp
  mech_model.cpp
  kinematics.cpp
  lagrange.cpp
  newton_euler.cpp
  expanded_form.cpp
  expects.cpp
  expect_check.cpp
  derivative.cpp
  dag_jacobians.cpp
  dag.cpp
  c_printer.cpp
  templates.cpp
  emission_dag.cpp
  spelling.cpp
  emit.cpp
  output_files.cpp
  stability.cpp)
target_compile_options(eomgen PRIVATE -Wall -Wextra)
# the runtime's tableaus are the one definition of every method's coefficients
target_compile_definitions(eomgen PRIVATE EOM_TABLEAUS_DEFAULT="${PROJECT_SOURCE_DIR}/runtime/tableaus.txt")
target_link_libraries(eomgen PRIVATE PkgConfig::GINAC)
