# Generator tests: parser and model errors, staleness of generated/, determinism, regeneration
# cache, strictness of the emitted C.
set(EOM_GEN_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/gen)

file(GLOB EOM_ERROR_CASES CONFIGURE_DEPENDS ${EOM_GEN_TESTS}/errors/*.def)
foreach(case IN LISTS EOM_ERROR_CASES)
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME gen_error_${case_name}
    COMMAND bash ${EOM_GEN_TESTS}/run_error_case.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${case})
endforeach()

add_test(NAME gen_generated_is_current
  COMMAND bash ${EOM_GEN_TESTS}/staleness.sh ${PROJECT_SOURCE_DIR}/generated ${EOM_GENERATED_DIR})
add_test(NAME runtime_erk_kernels_current
  COMMAND bash ${EOM_GEN_TESTS}/erk_kernels_current.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/runtime)
add_test(NAME gen_deterministic
  COMMAND bash ${EOM_GEN_TESTS}/determinism.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${EOM_MODELS_DEF} ${EOM_GENERATED_DIR})
add_test(NAME gen_regeneration_cache
  COMMAND bash ${EOM_GEN_TESTS}/cache.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${EOM_MODELS_DEF})
add_test(NAME gen_template_errors
  COMMAND bash ${EOM_GEN_TESTS}/template_errors.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${EOM_MODELS_DEF})
add_test(NAME gen_emitted_c_is_strict
  COMMAND bash ${EOM_GEN_TESTS}/strict_c.sh ${CMAKE_C_COMPILER} ${EOM_GENERATED_DIR} ${PROJECT_SOURCE_DIR}/runtime)

# `eomgen stability`: the exact stability functions and verdicts of the runtime's tableaus.
add_test(NAME gen_stability_heun3 COMMAND eomgen stability --method heun3)
set_tests_properties(gen_stability_heun3 PROPERTIES PASS_REGULAR_EXPRESSION
  "R\\(z\\) = 1 \\+ z \\+ 1/2\\*z\\^2 \\+ 1/6\\*z\\^3\n.*A-stable: no\n.*interval: \\|y\\| <= sqrt\\(3\\)")
add_test(NAME gen_stability_rk4 COMMAND eomgen stability --method rk4)
set_tests_properties(gen_stability_rk4 PROPERTIES PASS_REGULAR_EXPRESSION "interval: \\|y\\| <= sqrt\\(8\\)")
add_test(NAME gen_stability_radau5 COMMAND eomgen stability --method radau5)
set_tests_properties(gen_stability_radau5 PROPERTIES PASS_REGULAR_EXPRESSION "A-stable: yes\n  L-stable: yes")
add_test(NAME gen_stability_trapezoid COMMAND eomgen stability --method trapezoid)
set_tests_properties(gen_stability_trapezoid PROPERTIES PASS_REGULAR_EXPRESSION "A-stable: yes\n  L-stable: no")
# The long-decimal tableaus (rationals of hundreds of digits): the exact analysis finishes (primitive
# Sturm sequences) and its intervals agree with the runtime's complex evaluation of R(iy)
# (eom_stability_eval scanned along the axis gives 5.9603 and 2.7569).
add_test(NAME gen_stability_dop853 COMMAND eomgen stability --method dop853)
set_tests_properties(gen_stability_dop853 PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "A-stable: no\n  L-stable: no\n  imaginary-axis stability interval: \\|y\\| <= 5\\.9603")
add_test(NAME gen_stability_vern9 COMMAND eomgen stability --method vern9)
set_tests_properties(gen_stability_vern9 PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
  "A-stable: no\n  L-stable: no\n  imaginary-axis stability interval: \\|y\\| <= 2\\.7569")
# vern8: its decimals' rounding in the Taylor coefficients is taken as such (and said so), and its
# |R(iy)| exceeds 1 for every y > 0 (by 1e-18 at y = 0.1): interval 0, exactly; a tableau of 16
# digits is analysed as written.
add_test(NAME gen_stability_rounding
  COMMAND bash ${EOM_GEN_TESTS}/stability_rounding.sh $<TARGET_FILE:eomgen>)
set_tests_properties(gen_stability_rounding PROPERTIES TIMEOUT 60)
# Long rational coefficients as 20-digit decimals by default, exact with --exact (bc checks both).
add_test(NAME gen_stability_decimal
  COMMAND bash ${EOM_GEN_TESTS}/stability_decimal.sh $<TARGET_FILE:eomgen>)
set_tests_properties(gen_stability_decimal PROPERTIES TIMEOUT 120)
add_test(NAME gen_stability_unknown_method COMMAND eomgen stability --method nosuch)
set_tests_properties(gen_stability_unknown_method PROPERTIES WILL_FAIL TRUE)

# A model whose jac_x exceeds the per-function operation budget is emitted in pieces, and its
# mass_forcing too (emit/function_splitter.h); the 20-link pendulum (scripts/nlink.sh) is generated
# at build time and its jac_x and M checked.
set(_pieces_dir ${CMAKE_CURRENT_BINARY_DIR}/pieces)
add_custom_command(
  OUTPUT ${_pieces_dir}/nlink_planar_20.c ${_pieces_dir}/nlink_planar_20.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_pieces_dir}
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/nlink.sh 20 planar > ${_pieces_dir}/nlink.def
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen>
          --templates ${PROJECT_SOURCE_DIR}/templates --jac-x-form straight_line -o ${_pieces_dir} ${_pieces_dir}/nlink.def
  DEPENDS eomgen ${PROJECT_SOURCE_DIR}/scripts/nlink.sh ${EOM_TEMPLATE_FILES}
  COMMENT "eomgen: generating the 20-link pendulum (jac_x in pieces)"
  VERBATIM)
add_executable(gen_pieces_test ${EOM_GEN_TESTS}/test_pieces.c ${_pieces_dir}/nlink_planar_20.c)
target_include_directories(gen_pieces_test PRIVATE ${_pieces_dir})
target_compile_options(gen_pieces_test PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(gen_pieces_test PRIVATE eom_runtime)
add_test(NAME gen_jac_x_in_pieces COMMAND gen_pieces_test)
add_test(NAME gen_jac_x_is_pieced COMMAND grep -q "nlink_planar_20_jac_x_piece1(" ${_pieces_dir}/nlink_planar_20.c)

# jac_x as loops over the state columns is code of O(n) size, the straight-line route (3) O(n^2)
# (tests/gen/loops_size.sh: the 20- and 40-link planar pendulums).
add_test(NAME gen_jac_x_loops_size
  COMMAND bash ${EOM_GEN_TESTS}/loops_size.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${PROJECT_SOURCE_DIR}/scripts/nlink.sh)
set_tests_properties(gen_jac_x_loops_size PROPERTIES TIMEOUT 300 ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# Functions emitted in pieces (emit/function_splitter.h, eomgen --piece-operations) against the same
# functions printed whole, and a broken workspace store caught (tests/gen/split_pieces.sh).
add_test(NAME gen_split_pieces
  COMMAND bash ${EOM_GEN_TESTS}/split_pieces.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${PROJECT_SOURCE_DIR}/scripts/nlink.sh ${PROJECT_SOURCE_DIR}/scripts/tree.sh ${PROJECT_SOURCE_DIR}/runtime
          ${EOM_GEN_TESTS}/split_pieces.c)
set_tests_properties(gen_split_pieces PROPERTIES TIMEOUT 300 ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# The skeleton of a 30-link chain (model/skeleton.h): every point hangs from the one before it, the
# first from the origin. Expanding the chain's positions to compare them costs 2^n; the test's
# timeout catches a comparison that goes back to that.
add_test(NAME gen_skeleton_long_chain
  COMMAND bash -c "set -eu; d=$(mktemp -d); trap 'rm -rf $d' EXIT; bash \"$1\" 30 planar > $d/m.def; \"$2\" --templates \"$3\" -o $d $d/m.def; want=$(seq -s ' ' -1 28); got=$(sed -n '/_point_parents\\[/,/;/p' $d/nlink_planar_30.c | tr -d '\\n' | sed 's/.*= {//; s/}.*//; s/,/ /g' | tr -s ' ' | sed 's/^ //; s/ $//'); [ \"$got\" = \"$want\" ] || { echo \"parents: $got\"; echo \"want:    $want\"; exit 1; }"
          _ ${PROJECT_SOURCE_DIR}/scripts/nlink.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates)
set_tests_properties(gen_skeleton_long_chain PROPERTIES TIMEOUT 120 ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# mass_forcing's operations grow no faster than n^2 from 10 to 20 links (planar) and from 10 to 20
# coordinates (3-D): the Newton-Euler spelling's M, whose subtree loads GiNaC would otherwise
# flatten into O(n^3) operations (tests/gen/mass_forcing_growth.sh).
add_test(NAME gen_mass_forcing_growth
  COMMAND bash ${EOM_GEN_TESTS}/mass_forcing_growth.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${PROJECT_SOURCE_DIR}/scripts/nlink.sh)
set_tests_properties(gen_mass_forcing_growth PROPERTIES TIMEOUT 300 ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# jac_x route (3) is O(n) operations per state column: at most 55 per link and column at 20 and
# 40 planar links, at most 4.4 times more at twice the links, in pieces of at most 2000
# operations (tests/gen/jac_x_piece_growth.sh).
add_test(NAME gen_jac_x_piece_growth
  COMMAND bash ${EOM_GEN_TESTS}/jac_x_piece_growth.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${PROJECT_SOURCE_DIR}/scripts/nlink.sh)
set_tests_properties(gen_jac_x_piece_growth PROPERTIES TIMEOUT 300 ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# Units with fractional exponents parse and reach the descriptor's units table as written.
add_test(NAME gen_unit_fractions
  COMMAND bash -c "set -eu; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \"$1\" --templates \"$2\" -o $d \"$3\"; grep -q '\"m^(1/2)\", \"kg\\*m^(-1/2)\"' $d/unit_fractions.c"
          _ $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${PROJECT_SOURCE_DIR}/tests/gen/unit_fractions.def)
set_tests_properties(gen_unit_fractions PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# Every unit the generator writes (models.def's descriptors, the 1/s of a dimensionless
# coordinate's rate) parses back as the same unit.
add_test(NAME gen_units_read_back
  COMMAND bash ${EOM_GEN_TESTS}/unit_roundtrip.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${EOM_GENERATED_DIR} ${EOM_GEN_TESTS}/unit_roundtrip.def)
set_tests_properties(gen_units_read_back PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# jac_u of a mechanical model without inputs: 0 operations in --stats and the header, an empty
# body, a comment that says so.
add_test(NAME gen_jac_u_without_inputs
  COMMAND bash ${EOM_GEN_TESTS}/jac_u_without_inputs.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${PROJECT_SOURCE_DIR}/scripts/nlink.sh ${EOM_MODELS_DEF})
set_tests_properties(gen_jac_u_without_inputs PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# Unit test of the template filler (gen/emit/templates.*): edge cases of lines, blocks and errors.
add_executable(gen_templates_test ${EOM_GEN_TESTS}/templates_test.cpp)
target_link_libraries(gen_templates_test PRIVATE eom_emit)
target_compile_options(gen_templates_test PRIVATE -Wall -Wextra)
add_test(NAME gen_templates COMMAND gen_templates_test)
# Unit test of the zero-skipping matrix arithmetic (gen/symbolic/matrix_ops.*) against GiNaC's own.
add_executable(gen_matrix_ops_test ${EOM_GEN_TESTS}/matrix_ops_test.cpp)
target_compile_options(gen_matrix_ops_test PRIVATE -Wall -Wextra)
target_link_libraries(gen_matrix_ops_test PRIVATE eom_symbolic)
add_test(NAME gen_matrix_ops COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:gen_matrix_ops_test>)
add_executable(gen_parse_number_test ${EOM_GEN_TESTS}/parse_number_test.cpp)
target_compile_options(gen_parse_number_test PRIVATE -Wall -Wextra)
target_link_libraries(gen_parse_number_test PRIVATE eom_symbolic)
add_test(NAME gen_parse_number COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:gen_parse_number_test>)
# Unit test of the function table (gen/symbolic/builtin_functions.*): for every entry, GiNaC's and
# the DAG's derivative against a finite difference of the double value, the 50-digit value against
# the double one and GiNaC's.
add_executable(gen_builtin_functions_test ${EOM_GEN_TESTS}/builtin_functions_test.cpp)
target_compile_options(gen_builtin_functions_test PRIVATE -Wall -Wextra)
target_link_libraries(gen_builtin_functions_test PRIVATE eom_ir)
add_test(NAME gen_builtin_functions COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:gen_builtin_functions_test>)

# Hostile input: lexical edge cases (CRLF, byte-order mark, descriptions that would break C
# comments), inputs at the resource limits, generations killed during the write, a write failing
# part-way.
add_test(NAME gen_lexical
  COMMAND bash ${EOM_GEN_TESTS}/lexical.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${CMAKE_C_COMPILER}
          ${PROJECT_SOURCE_DIR}/runtime)
# Constants whose double arithmetic would cancel or meet a pole are emitted as their exact value
# rounded once (against Taylor series in awk).
add_test(NAME gen_constant_folding
  COMMAND bash ${EOM_GEN_TESTS}/constant_folding.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${CMAKE_C_COMPILER}
          ${PROJECT_SOURCE_DIR}/runtime)
add_test(NAME gen_usage_errors
  COMMAND bash ${EOM_GEN_TESTS}/usage.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates)
add_test(NAME gen_limits
  COMMAND bash ${EOM_GEN_TESTS}/limits.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates ${CMAKE_C_COMPILER}
          ${PROJECT_SOURCE_DIR}/runtime $<BOOL:${EOM_SANITIZE}>)
set_tests_properties(gen_limits PROPERTIES TIMEOUT 900)
add_test(NAME gen_kill_during_write
  COMMAND bash ${EOM_GEN_TESTS}/kill_write.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates 40)
add_test(NAME gen_write_failure
  COMMAND bash ${EOM_GEN_TESTS}/write_failure.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates)
set_tests_properties(gen_lexical gen_limits gen_kill_during_write gen_write_failure gen_constant_folding PROPERTIES
  ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# The libFuzzer target (fuzz/), in the sanitizer build where clang is present: built as a project
# of its own with clang, then run with a fixed seed on a fixed number of inputs from the seeds
# alone (reproducible), compiling every emitted C file.
find_program(EOM_CLANGXX NAMES clang++ clang++-14)
if(EOM_SANITIZE AND EOM_CLANGXX)
  set(_fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)
  add_custom_target(fuzz_generator ALL
    COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR}/fuzz -B ${_fuzz_dir} -DCMAKE_BUILD_TYPE=Release
            -DCMAKE_CXX_COMPILER=${EOM_CLANGXX}
    COMMAND ${CMAKE_COMMAND} --build ${_fuzz_dir}
    COMMENT "building the libFuzzer target with clang"
    VERBATIM)
  add_test(NAME gen_fuzz
    COMMAND bash ${PROJECT_SOURCE_DIR}/fuzz/run.sh --build ${_fuzz_dir} --runs 6000 --seconds 90 --fresh --no-rebuild --compile)
  set_tests_properties(gen_fuzz PROPERTIES TIMEOUT 300)
endif()

# The emitted arithmetic keeps the user's grouping, and long and deep models generate
# (tests/gen/grouping/test_grouping.cpp says against what).
set(_grouping_dir ${CMAKE_CURRENT_BINARY_DIR}/grouping)
# the let chains' length: within the composed-depth limit (four levels a line; gen/budget.h)
set(_grouping_chain 4000)
set(_grouping_models grp_cancel grp_kinetics long_sum poly_chain sin_chain)
set(_grouping_sources "")
foreach(_m IN LISTS _grouping_models)
  list(APPEND _grouping_sources ${_grouping_dir}/${_m}.c)
endforeach()
add_custom_command(
  OUTPUT ${_grouping_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_grouping_dir}
  COMMAND bash ${EOM_GEN_TESTS}/grouping/long_models.sh 20000 ${_grouping_chain} > ${_grouping_dir}/long.def
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen>
          --templates ${PROJECT_SOURCE_DIR}/templates -o ${_grouping_dir} ${EOM_GEN_TESTS}/grouping/grouping.def
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen>
          --templates ${PROJECT_SOURCE_DIR}/templates -o ${_grouping_dir} ${_grouping_dir}/long.def
  DEPENDS eomgen ${EOM_GEN_TESTS}/grouping/grouping.def ${EOM_GEN_TESTS}/grouping/long_models.sh ${EOM_TEMPLATE_FILES}
  COMMENT "eomgen: generating the grouping test's models"
  VERBATIM)
add_library(gen_grouping_models STATIC ${_grouping_sources})
target_include_directories(gen_grouping_models PUBLIC ${_grouping_dir} ${PROJECT_SOURCE_DIR}/runtime)
# -O0: gcc takes minutes to optimize the 20,000-term functions, and only their values are tested
target_compile_options(gen_grouping_models PRIVATE ${EOM_STRICT_C_FLAGS} -O0)
add_executable(gen_grouping_test ${EOM_GEN_TESTS}/grouping/test_grouping.cpp)
target_compile_options(gen_grouping_test PRIVATE -Wall -Wextra)
target_compile_definitions(gen_grouping_test PRIVATE EOM_CHAIN_LENGTH=${_grouping_chain})
target_link_libraries(gen_grouping_test PRIVATE gen_grouping_models eom_runtime PkgConfig::GINAC)
add_test(NAME gen_grouping COMMAND gen_grouping_test)
set_tests_properties(gen_grouping PROPERTIES TIMEOUT 60)

# Kane's method: the Kane models of models.def and tests/gen/kane_cases.def
# proved, and each model's M and f against Lagrange's equations of the same model projected on its
# speeds (tests/gen/kane_test.cpp).
add_executable(gen_kane_test ${EOM_GEN_TESTS}/kane_test.cpp)
target_compile_options(gen_kane_test PRIVATE -Wall -Wextra)
target_link_libraries(gen_kane_test PRIVATE eom_check)
add_test(NAME gen_kane_vs_lagrange COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
         $<TARGET_FILE:gen_kane_test> ${EOM_MODELS_DEF})
add_test(NAME gen_kane_cases_vs_lagrange COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
         $<TARGET_FILE:gen_kane_test> ${EOM_GEN_TESTS}/kane_cases.def)
# M and f deferred to their first read above kNestedMaxCoordinates: the hand-derived expect lines
# of deferred_cases.def proved by eomgen, and the deferred M and f against the kinetic energy by
# polarization and the Newton-Euler residual (tests/gen/deferred_mass_test.cpp), on those models
# and a 13-link chain.
add_executable(gen_deferred_mass_test ${EOM_GEN_TESTS}/deferred_mass_test.cpp)
target_compile_options(gen_deferred_mass_test PRIVATE -Wall -Wextra)
target_link_libraries(gen_deferred_mass_test PRIVATE eom_check eom_linearize)
add_test(NAME gen_deferred_mass_expects COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
         $<TARGET_FILE:eomgen> --check ${EOM_GEN_TESTS}/deferred_cases.def)
add_test(NAME gen_deferred_mass
  COMMAND bash -c "set -eu; d=$(mktemp -d); trap 'rm -rf $d' EXIT; bash \"$1\" 13 planar chain13 > $d/chain13.def; ASAN_OPTIONS=detect_leaks=0 \"$2\" \"$3\" $d/chain13.def"
          _ ${PROJECT_SOURCE_DIR}/scripts/nlink.sh $<TARGET_FILE:gen_deferred_mass_test> ${EOM_GEN_TESTS}/deferred_cases.def)
# Orientation states below a moving frame: the hand-derived expect lines of orientation_cases.def.
add_test(NAME gen_orientation_cases COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
         $<TARGET_FILE:eomgen> --check ${EOM_GEN_TESTS}/orientation_cases.def)

# The emitted LDL^T factorization and solve (gen/emit/ldlt.*), both forms, n = 1..12, against
# Gaussian elimination with partial pivoting, and its EOM_ERR_SINGULAR_MASS on indefinite and
# singular M (tests/gen/ldlt_test.c), compiled with the emitted code's strict flags.
add_executable(gen_ldlt_print ${EOM_GEN_TESTS}/ldlt_print.cpp)
target_link_libraries(gen_ldlt_print PRIVATE eom_emit)
target_compile_options(gen_ldlt_print PRIVATE -Wall -Wextra)
set(_ldlt_cases ${CMAKE_CURRENT_BINARY_DIR}/ldlt_cases.c)
add_custom_command(OUTPUT ${_ldlt_cases}
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:gen_ldlt_print> > ${_ldlt_cases}
  DEPENDS gen_ldlt_print
  COMMENT "writing the LDL^T test cases"
  VERBATIM)
add_executable(gen_ldlt_test ${EOM_GEN_TESTS}/ldlt_test.c ${_ldlt_cases})
target_include_directories(gen_ldlt_test PRIVATE ${EOM_GEN_TESTS})
target_compile_options(gen_ldlt_test PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(gen_ldlt_test PRIVATE eom_runtime m)
add_test(NAME gen_ldlt COMMAND gen_ldlt_test)
# M by the composite-rigid-body algorithm and f by the recursive Newton-Euler algorithm on the
# articulated recursion's links (gen/emit/articulated_mass.h) against the derived M and f at random
# states, and M positive definite (tests/gen/articulated_mass_test.cpp), on the adversarial
# mechanisms of tests/mech/articulated.def, the chain and tree of articulated_chain.def, a 3-D
# chain and the tree of scripts/tree.sh 1; and two builds of the spelling with a deliberate
# mistake (a child left out of the composite inertias; the walk to the base without its
# transforms), which must fail.
set(_crba_models ${PROJECT_SOURCE_DIR}/tests/mech/articulated.def ${PROJECT_SOURCE_DIR}/tests/mech/articulated_chain.def)
set(_crba_run "set -eu; d=$(mktemp -d); trap 'rm -rf $d' EXIT; bash \"$1\" 4 3d chain4_3d > $d/chain.def; bash \"$2\" 1 tree_8 > $d/tree.def; t=$3; shift 3; ASAN_OPTIONS=detect_leaks=0 \"$t\" \"$@\" $d/chain.def $d/tree.def")
add_executable(gen_articulated_mass_test ${EOM_GEN_TESTS}/articulated_mass_test.cpp)
target_compile_options(gen_articulated_mass_test PRIVATE -Wall -Wextra)
target_link_libraries(gen_articulated_mass_test PRIVATE eom_check eom_linearize)
add_test(NAME gen_articulated_mass COMMAND bash -c "${_crba_run}" _ ${PROJECT_SOURCE_DIR}/scripts/nlink.sh ${PROJECT_SOURCE_DIR}/scripts/tree.sh
         $<TARGET_FILE:gen_articulated_mass_test> ${_crba_models})
foreach(_mutant 1 2)
  # the mutant's own copy of the spelling comes before the library's in the link
  add_executable(gen_articulated_mass_mutant${_mutant} ${EOM_GEN_TESTS}/articulated_mass_test.cpp ${PROJECT_SOURCE_DIR}/gen/emit/articulated_mass.cpp)
  target_compile_definitions(gen_articulated_mass_mutant${_mutant} PRIVATE EOMGEN_CRBA_MUTANT=${_mutant})
  target_link_libraries(gen_articulated_mass_mutant${_mutant} PRIVATE eom_check eom_linearize)
  add_test(NAME gen_articulated_mass_mutant${_mutant} COMMAND bash -c "${_crba_run}" _ ${PROJECT_SOURCE_DIR}/scripts/nlink.sh ${PROJECT_SOURCE_DIR}/scripts/tree.sh
           $<TARGET_FILE:gen_articulated_mass_mutant${_mutant}> --expect-failure ${_crba_models})
endforeach()
