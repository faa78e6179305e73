# Unit test of the expect comparison engine (gen/check/expect_check.*): a plain executable that returns
# nonzero and prints what failed. Included from tests/CMakeLists.txt.
add_executable(gen_expect_check_test ${PROJECT_SOURCE_DIR}/tests/gen/expect_check_test.cpp)
target_compile_options(gen_expect_check_test PRIVATE -Wall -Wextra)
target_link_libraries(gen_expect_check_test PRIVATE eom_check)
# The test re-runs itself twice (--dump) to compare texts across processes. CLN leaks one static
# allocation at start-up, so leak checking is off under EOM_SANITIZE, as for eomgen.
add_test(NAME gen_expect_check
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:gen_expect_check_test>)
set_tests_properties(gen_expect_check PROPERTIES TIMEOUT 120)

# Unit test of gen/check/identity_proof: the identities the random points prove everywhere.
add_executable(gen_identity_proof_test ${PROJECT_SOURCE_DIR}/tests/gen/identity_proof_test.cpp)
target_compile_options(gen_identity_proof_test PRIVATE -Wall -Wextra)
target_link_libraries(gen_identity_proof_test PRIVATE eom_check)
add_test(NAME gen_identity_proof
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:gen_identity_proof_test>)
