# Runs one eomsim command line and checks its exit status, stdout and stderr.
#   cmake -DEXE=path -DARGS="a|b|c" -DEXPECT_RC=0 [-DSTDOUT_RE=regex] [-DSTDERR_RE=regex] -P expect_cli.cmake
# Arguments are separated by '|' because ';' would split them on the way through add_test. A
# failing run (EXPECT_RC != 0) must print exactly one line on stderr: the CLI contract.
string(REPLACE "|" ";" _args "${ARGS}")
execute_process(COMMAND ${EXE} ${_args}
                RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
set(_fail "")
if(NOT "${_rc}" STREQUAL "${EXPECT_RC}")
  string(APPEND _fail "exit status ${_rc}, expected ${EXPECT_RC}\n")
endif()
if(DEFINED STDOUT_RE AND NOT _out MATCHES "${STDOUT_RE}")
  string(APPEND _fail "stdout does not match '${STDOUT_RE}'\n")
endif()
if(DEFINED STDERR_RE AND NOT _err MATCHES "${STDERR_RE}")
  string(APPEND _fail "stderr does not match '${STDERR_RE}'\n")
endif()
if(NOT EXPECT_RC STREQUAL "0" AND NOT _err MATCHES "^eomsim: [^\n]+\n$")
  string(APPEND _fail "stderr is not one 'eomsim: ' line\n")
endif()
if(EXPECT_RC STREQUAL "0" AND NOT _err STREQUAL "")
  string(APPEND _fail "unexpected stderr on success\n")
endif()
if(_fail)
  message(FATAL_ERROR "eomsim ${ARGS}\n${_fail}--- stdout:\n${_out}--- stderr:\n${_err}")
endif()
