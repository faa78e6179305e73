# Mechanical-model tests (all named mech_*): the generated helicopter and double pendulum against
# the hand-written references in tests/reference/, energy conservation under RK4, mass-matrix
# form against `option explicit`, error codes at a singular mass matrix and non-finite states,
# and helicopter physics that does not depend on the generator. C99 under the strict warnings.
# The linear solve of the hand-written references (also the gyrocompass reference's, which needs
# no generated code).
add_library(eom_mech_solve STATIC ${CMAKE_CURRENT_LIST_DIR}/mech/mech_solve.c)
target_include_directories(eom_mech_solve PUBLIC ${CMAKE_CURRENT_LIST_DIR}/mech)
target_compile_options(eom_mech_solve PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_mech_solve PUBLIC m)

if(NOT TARGET eom_generated)
  message(STATUS "mech tests need the eom_generated library; skipped")
  return()
endif()

set(_mech_dir ${CMAKE_CURRENT_LIST_DIR}/mech)
set(_mech_ref_dir ${CMAKE_CURRENT_LIST_DIR}/reference)

# The two hand-written references and the shared helpers.
add_library(eom_mech_support STATIC
  ${_mech_ref_dir}/helicopter_ref.c
  ${_mech_ref_dir}/double_pendulum_ref.c
  ${_mech_dir}/mech_util.c
  ${_mech_dir}/mech_find.c)
target_include_directories(eom_mech_support PUBLIC ${_mech_ref_dir} ${_mech_dir})
target_compile_options(eom_mech_support PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_mech_support PUBLIC eom_mech_solve eom_runtime m)

foreach(_t helicopter_difftest double_pendulum_difftest energy errors helicopter_physics kapitza)
  eom_c_test(mech_${_t} ${_mech_dir}/test_${_t}.c LIBS eom_mech_support eom_generated)
endforeach()

# Generates the models of a test .def file at build time into their own directory and static
# library <lib>. MODELS names the models to compile (default: every model of the file, read when
# CMake configures, which the file's edits then repeat). The file's registry, eom_models.c (a
# second eom_all_models), is compiled only WITH_REGISTRY, for a program that links no other. ARGS
# are more eomgen options (e.g. --spelling articulated).
function(mech_generated_library lib def)
  cmake_parse_arguments(ARG "WITH_REGISTRY" "" "MODELS;ARGS" ${ARGN})
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/${lib})
  set(_args ${ARG_ARGS})
  set(_models ${ARG_MODELS})
  if(_models)
    foreach(_m IN LISTS _models)
      list(APPEND _args --model ${_m})
    endforeach()
  else()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${def})
    file(STRINGS ${def} _lines REGEX "^[ \t]*model[ \t]+[A-Za-z_][A-Za-z0-9_]*")
    foreach(_line IN LISTS _lines)
      string(REGEX REPLACE "^[ \t]*model[ \t]+([A-Za-z_][A-Za-z0-9_]*).*" "\\1" _m "${_line}")
      list(APPEND _models ${_m})
    endforeach()
  endif()
  set(_sources "")
  set(_files ${_dir}/eom_models.c)
  foreach(_m IN LISTS _models)
    list(APPEND _sources ${_dir}/${_m}.c)
    list(APPEND _files ${_dir}/${_m}.c ${_dir}/${_m}.h)
  endforeach()
  if(ARG_WITH_REGISTRY)
    list(APPEND _sources ${_dir}/eom_models.c)
  endif()
  add_custom_command(
    OUTPUT ${_dir}/.stamp
    BYPRODUCTS ${_files}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_dir}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen>
            --templates ${PROJECT_SOURCE_DIR}/templates ${_args} -o ${_dir} ${def}
    COMMAND ${CMAKE_COMMAND} -E touch ${_dir}/.stamp
    DEPENDS eomgen ${def} ${EOM_TEMPLATE_FILES}
    COMMENT "eomgen: generating the models of ${def}"
    VERBATIM)
  add_custom_target(${lib}_generate DEPENDS ${_dir}/.stamp)
  add_library(${lib} STATIC ${_sources})
  add_dependencies(${lib} ${lib}_generate)
  target_include_directories(${lib} PUBLIC ${_dir} ${PROJECT_SOURCE_DIR}/runtime)
  target_compile_options(${lib} PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(${lib} PUBLIC m)
endfunction()

# Mass-matrix form against `option explicit`: explicit_pair.def holds each model twice.
mech_generated_library(eom_mech_pairs ${_mech_dir}/explicit_pair.def MODELS
  dp_mm dp_ex heli_mm heli_ex top_mm top_ex ks_mm ks_ex)

# Changing masses and inertias, inertias in other axes (test_variable_mass.c, test_energy.c).
mech_generated_library(eom_mech_vm ${_mech_dir}/variable_mass.def MODELS
  vm_inertia vm_mass_q vm_mass_t vm_gravity vm_five vm_energy axes_given axes_hand axes_quarter fold_constants)
target_link_libraries(mech_energy PRIVATE eom_mech_vm)

# The humanoid-like tree of scripts/tree.sh with one segment a limb (8 rigid bodies with full
# inertia, 10 coordinates), written and generated at build time, so that the script's model keeps
# generating and conserving T + U (test_energy.c). bench/aba_bench.sh times its 40-body version.
set(_tree_dir ${CMAKE_CURRENT_BINARY_DIR}/tree)
add_custom_command(
  OUTPUT ${_tree_dir}/tree_8.c ${_tree_dir}/tree_8.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_tree_dir}
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/tree.sh 1 > ${_tree_dir}/tree.def
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:eomgen>
          --templates ${PROJECT_SOURCE_DIR}/templates -o ${_tree_dir} ${_tree_dir}/tree.def
  DEPENDS eomgen ${PROJECT_SOURCE_DIR}/scripts/tree.sh ${EOM_TEMPLATE_FILES}
  COMMENT "eomgen: generating the 8-body tree of scripts/tree.sh"
  VERBATIM)
add_library(eom_mech_tree STATIC ${_tree_dir}/tree_8.c)
target_include_directories(eom_mech_tree PUBLIC ${_tree_dir} ${PROJECT_SOURCE_DIR}/runtime)
target_compile_options(eom_mech_tree PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(eom_mech_tree PUBLIC m)
target_link_libraries(mech_energy PRIVATE eom_mech_tree)

eom_c_test(mech_variable_mass ${_mech_dir}/test_variable_mass.c LIBS eom_mech_support eom_mech_vm)

add_executable(mech_explicit_pair ${_mech_dir}/test_explicit_pair.c)
target_compile_options(mech_explicit_pair PRIVATE ${EOM_STRICT_C_FLAGS})
target_link_libraries(mech_explicit_pair PRIVATE eom_mech_support eom_mech_pairs)
target_compile_definitions(mech_explicit_pair PRIVATE MECH_HAVE_HELI_EX=1)
add_test(NAME mech_explicit_pair COMMAND mech_explicit_pair)
set_tests_properties(mech_explicit_pair PROPERTIES TIMEOUT 60)


# The articulated-body spelling against the mass-matrix spelling and the explicit form
# (tests/mech/articulated.def, one file generated into two libraries with different spellings).
mech_generated_library(eom_mech_articulated ${_mech_dir}/articulated.def MODELS tree_ab tree_kab arm_ab rig_ab rig_kab
  ARGS --spelling articulated --jac-x-form straight_line)
mech_generated_library(eom_mech_articulated_mm ${_mech_dir}/articulated.def MODELS tree_mm arm_mm arm_ex rig_mm
  ARGS --spelling mass_matrix)
# a long chain and a tree of full bodies (tests/mech/articulated_chain.def), the same two ways
mech_generated_library(eom_mech_articulated_chain ${_mech_dir}/articulated_chain.def MODELS chain12_ab tree8_ab
  ARGS --spelling articulated --jac-x-form straight_line)
mech_generated_library(eom_mech_articulated_chain_mm ${_mech_dir}/articulated_chain.def MODELS chain12_mm tree8_mm
  ARGS --spelling mass_matrix)
# jac_x as loops over the state columns (gen/emit/articulated_loops.h): the _ab and _kab models of
# both files again as _abl and _kabl (renamed copies written when CMake configures), and a 3-D
# chain of scripts/nlink.sh three ways (loops, straight-line, mass matrix)
set(_loops_dir ${CMAKE_CURRENT_BINARY_DIR}/articulated_loops_defs)
file(MAKE_DIRECTORY ${_loops_dir})
foreach(_def articulated articulated_chain)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_mech_dir}/${_def}.def)
  file(READ ${_mech_dir}/${_def}.def _text)
  string(REGEX REPLACE "(\nmodel [a-z0-9]+_k?ab) " "\\1l " _text "${_text}")
  file(WRITE ${_loops_dir}/${_def}.def.new "${_text}")
  configure_file(${_loops_dir}/${_def}.def.new ${_loops_dir}/${_def}.def COPYONLY)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/nlink.sh)
foreach(_way l s m)
  execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/nlink.sh 5 3d chain5d_${_way} OUTPUT_FILE ${_loops_dir}/chain5d_${_way}.def.new)
  configure_file(${_loops_dir}/chain5d_${_way}.def.new ${_loops_dir}/chain5d_${_way}.def COPYONLY)
endforeach()
mech_generated_library(eom_mech_articulated_loops ${_loops_dir}/articulated.def MODELS tree_abl tree_kabl arm_abl rig_abl rig_kabl
  ARGS --spelling articulated --jac-x-form loops)
mech_generated_library(eom_mech_articulated_chain_loops ${_loops_dir}/articulated_chain.def MODELS chain12_abl tree8_abl
  ARGS --spelling articulated --jac-x-form loops)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/tree.sh)
execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/tree.sh 1 tree8l OUTPUT_FILE ${_loops_dir}/tree8l.def.new)
configure_file(${_loops_dir}/tree8l.def.new ${_loops_dir}/tree8l.def COPYONLY)
mech_generated_library(eom_mech_tree8l ${_loops_dir}/tree8l.def WITH_REGISTRY ARGS --spelling articulated --jac-x-form loops)
mech_generated_library(eom_mech_chain5d_l ${_loops_dir}/chain5d_l.def ARGS --spelling articulated --jac-x-form loops)
mech_generated_library(eom_mech_chain5d_s ${_loops_dir}/chain5d_s.def ARGS --spelling articulated --jac-x-form straight_line)
mech_generated_library(eom_mech_chain5d_m ${_loops_dir}/chain5d_m.def ARGS --spelling mass_matrix)
eom_c_test(mech_articulated ${_mech_dir}/test_articulated.c LIBS eom_mech_support eom_mech_articulated eom_mech_articulated_mm
  eom_mech_articulated_chain eom_mech_articulated_chain_mm eom_mech_articulated_loops eom_mech_articulated_chain_loops
  eom_mech_chain5d_l eom_mech_chain5d_s eom_mech_chain5d_m)
# the loop form byte-identical across processes, model orders and symbol offsets
# (tests/gen/determinism.sh, with eomgen's options given by a wrapper) on a 3-D chain and a tree
add_test(NAME gen_deterministic_loops
  COMMAND bash -c "set -eu; d=$(mktemp -d); trap 'rm -rf $d' EXIT; printf '#!/bin/sh\\nexec \"%s\" --spelling articulated --jac-x-form loops \"$@\"\\n' \"$1\" > $d/eomgen; chmod +x $d/eomgen; grep -q _jac_x_loops0 \"$4\"/chain5d_l.c; grep -q _jac_x_loops0 \"$6\"/tree8l.c; bash \"$2\" $d/eomgen \"$7\" \"$3\" \"$4\"; bash \"$2\" $d/eomgen \"$7\" \"$5\" \"$6\""
          bash $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/tests/gen/determinism.sh ${_loops_dir}/chain5d_l.def
          ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_chain5d_l ${_loops_dir}/tree8l.def ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_tree8l
          ${PROJECT_SOURCE_DIR}/templates)
set_tests_properties(gen_deterministic_loops PROPERTIES TIMEOUT 300 ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
# the _abl models' jac_x really is the loop form, the _ab ones' not
add_test(NAME mech_articulated_loops_spelled
  COMMAND bash -c "for m in eom_mech_articulated_loops/tree_abl eom_mech_articulated_loops/tree_kabl eom_mech_articulated_loops/arm_abl eom_mech_articulated_loops/rig_abl eom_mech_articulated_loops/rig_kabl eom_mech_articulated_chain_loops/chain12_abl eom_mech_articulated_chain_loops/tree8_abl eom_mech_chain5d_l/chain5d_l; do grep -q '_jac_x_loops0(' $m.c && grep -q 'for (c = ' $m.c || exit 1; done; for m in eom_mech_articulated/rig_ab eom_mech_articulated_chain/chain12_ab eom_mech_chain5d_s/chain5d_s; do grep -q \"solved by the articulated-body recursion's factors\" $m.h && ! grep -q '_jac_x_loops0(' $m.c || exit 1; done"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# the _ab models really are spelled by the recursion (--spelling articulated falls back silently
# where a model is not a candidate), their jac_x by the recursive Newton-Euler algorithm's
# analytic derivatives solved with the recursion's factors (articulated_jacobian.h), arm_ab's
# jac_u by either articulated route (the fewer operations), and the _mm ones not
add_test(NAME mech_articulated_spelled
  COMMAND bash -c "for m in tree_ab tree_kab arm_ab rig_ab rig_kab ../eom_mech_articulated_chain/chain12_ab ../eom_mech_articulated_chain/tree8_ab; do grep -q 'by the articulated-body recursion' $m.h && grep -q \"solved by the articulated-body recursion's factors\" $m.h && grep -q -e _jac_x_column0 -e _jac_x_piece0 $m.c || exit 1; done; grep -Eq '^/[*] d udot/du (by differentiating the articulated-body recursion|= M.-1 d.f - M a./du, M.-1 applied by the articulated-body)' arm_ab.c && grep -q \"the recursive Newton-Euler algorithm's derivative\" ../eom_mech_articulated_chain/tree8_ab.c && grep -q \"the recursive Newton-Euler algorithm's derivative\" ../eom_mech_articulated_chain/chain12_ab.c && ! grep -q 'articulated-body' ../eom_mech_articulated_mm/tree_mm.h && ! grep -q 'articulated-body' ../eom_mech_articulated_chain_mm/tree8_mm.h"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_articulated)

# The articulated spelling's pivot test, relative to M_ii (tests/mech/articulated_pivot.def, one
# file generated into three libraries: articulated, mass-matrix and default spelling).
mech_generated_library(eom_mech_pivot_ab ${_mech_dir}/articulated_pivot.def MODELS coax_ab pair_ab chain_ab near_ab far_ab tight_ab slide_ab
  ARGS --spelling articulated)
mech_generated_library(eom_mech_pivot_mm ${_mech_dir}/articulated_pivot.def MODELS coax_mm pair_mm chain_mm near_mm far_mm tight_mm slide_mm
  ARGS --spelling mass_matrix)
mech_generated_library(eom_mech_pivot_auto ${_mech_dir}/articulated_pivot.def MODELS coax_auto)
eom_c_test(mech_articulated_pivot ${_mech_dir}/test_articulated_pivot.c
  LIBS eom_mech_support eom_mech_pivot_ab eom_mech_pivot_mm eom_mech_pivot_auto)
# coax_ab and coax_auto are spelled by the recursion (rhs); pair_ab, chain_ab and near_ab in rhs,
# jac_x (in pieces solved by its factors, as --spelling articulated takes it) and jac_u (either of
# its routes); coax_mm not
add_test(NAME mech_articulated_pivot_spelled
  COMMAND bash -c "grep -q 'by the articulated-body recursion' ../eom_mech_pivot_ab/coax_ab.h || exit 1; for m in ../eom_mech_pivot_ab/pair_ab ../eom_mech_pivot_ab/chain_ab ../eom_mech_pivot_ab/near_ab; do grep -q 'by the articulated-body recursion' $m.h && grep -q \"solved by the articulated-body recursion's factors\" $m.h && grep -Eq '^/[*] d udot/du (by differentiating the articulated-body recursion|= M.-1 d.f - M a./du, M.-1 applied by the articulated-body)' $m.c || exit 1; done; grep -q 'by the articulated-body recursion' coax_auto.h && ! grep -q 'articulated-body' ../eom_mech_pivot_mm/coax_mm.h"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_pivot_auto)

# Models where the default choice takes the articulated spelling: strict C99, and byte-identical
# across processes, model orders and symbol offsets (tests/gen/articulated_cases.def).
mech_generated_library(eom_mech_articulated_cases ${PROJECT_SOURCE_DIR}/tests/gen/articulated_cases.def)
add_test(NAME gen_emitted_c_is_strict_articulated
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/gen/strict_c.sh ${CMAKE_C_COMPILER} ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_articulated_cases
          ${PROJECT_SOURCE_DIR}/runtime)
add_test(NAME gen_deterministic_articulated
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/gen/determinism.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${PROJECT_SOURCE_DIR}/tests/gen/articulated_cases.def ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_articulated_cases)
add_test(NAME gen_articulated_chosen
  COMMAND bash -c "grep -q 'by the articulated-body recursion' chain8_planar.h && grep -q 'by the articulated-body recursion' chain6_3d.h && grep -q \"solved by the articulated-body recursion's factors\" chain24_planar.h"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_articulated_cases)
# mass_forcing by the composite-rigid-body algorithm where it counts fewer operations than the
# derived spellings (gen/emit/spelling.h): on these chains, not on the double pendulum of models.def
add_test(NAME gen_composite_chosen
  COMMAND bash -c "for m in chain8_planar chain6_3d chain24_planar; do grep -q 'composite-rigid-body algorithm, f by Newton-Euler' $m.c || exit 1; done; ! grep -q 'composite-rigid-body' \"$0\"/double_pendulum.c" ${PROJECT_SOURCE_DIR}/generated
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_articulated_cases)

# Kane's method against Lagrange's on the same mechanisms (tests/mech/kane_pairs.def).
mech_generated_library(eom_mech_kane_pairs ${_mech_dir}/kane_pairs.def WITH_REGISTRY)
eom_c_test(mech_kane_pairs ${_mech_dir}/test_kane_pairs.c LIBS eom_mech_support eom_mech_kane_pairs)

# Speed blocks solved numerically at run time (tests/mech/kinematic_solve.def).
mech_generated_library(eom_mech_kinematic_solve ${_mech_dir}/kinematic_solve.def)
eom_c_test(mech_kinematic_solve ${_mech_dir}/test_kinematic_solve.c LIBS eom_mech_support eom_mech_kinematic_solve)
# the numeric blocks' emitted C strict, without allocation or mutable globals
add_test(NAME gen_emitted_c_is_strict_kinematic_solve
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/gen/strict_c.sh ${CMAKE_C_COMPILER} ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_kinematic_solve
          ${PROJECT_SOURCE_DIR}/runtime)
# the numeric blocks' output byte-identical across processes, model orders and symbol offsets
add_test(NAME gen_deterministic_kinematic_solve
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/gen/determinism.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${_mech_dir}/kinematic_solve.def ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_kinematic_solve)

# jac_u where M depends on an input (tests/mech/input_dependent_mass.def).
mech_generated_library(eom_mech_input_mass ${_mech_dir}/input_dependent_mass.def)
eom_c_test(mech_input_dependent_mass ${_mech_dir}/test_input_dependent_mass.c LIBS eom_mech_support eom_mech_input_mass)

# Orientation models' output byte-identical across processes, model orders and symbol offsets
# (tests/gen/orientation_cases.def).
mech_generated_library(eom_mech_orientation_cases ${PROJECT_SOURCE_DIR}/tests/gen/orientation_cases.def)
add_test(NAME gen_deterministic_orientation
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/gen/determinism.sh $<TARGET_FILE:eomgen> ${PROJECT_SOURCE_DIR}/templates
          ${PROJECT_SOURCE_DIR}/tests/gen/orientation_cases.def ${CMAKE_CURRENT_BINARY_DIR}/eom_mech_orientation_cases)
