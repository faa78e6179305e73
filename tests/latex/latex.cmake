# `eomgen latex` (gen/tex): the documents typeset by pdflatex and their text, read back by
# pdftotext, against transcriptions by hand (tests/latex/render.sh, check_equations.cpp).
set(_latex_dir ${CMAKE_CURRENT_LIST_DIR})
add_executable(latex_check_equations ${_latex_dir}/check_equations.cpp)
target_compile_options(latex_check_equations PRIVATE -Wall -Wextra)
add_test(NAME gen_latex_render COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 bash ${_latex_dir}/render.sh
         $<TARGET_FILE:eomgen> $<TARGET_FILE:latex_check_equations> ${EOM_MODELS_DEF} ${_latex_dir}/cases.def)
set_tests_properties(gen_latex_render PROPERTIES TIMEOUT 300)
# The sum keeps its parentheses when it is a factor beside \frac{1}{m} (without them only its
# first term would be divided).
add_test(NAME gen_latex_long_numerator
  COMMAND bash -c "set -eu; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \"$1\" latex -o $d/l.tex \"$2\"; grep -q 'dot{x} &= .frac{1}{m}.,(.alpha' $d/l.tex"
          _ $<TARGET_FILE:eomgen> ${CMAKE_CURRENT_LIST_DIR}/long_numerator.def)
set_tests_properties(gen_latex_long_numerator PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
