# The generator: C++17 on GiNaC and CLN (symbolics; the expect checks' high-precision numerics are CLN's).
# One static library per stage folder (each folder's README.md says what it owns and what it may
# include); eomgen and the tests link them. Data flows one way:
#   lang -> symbolic -> model -> mechanics -> check -> ir -> emit -> output;  rk -> output;
#   emit -> linearize -> tex;  app -> all.

# GiNaC and CLN as an interface the stage libraries and every program linking them share.
add_library(eom_ginac INTERFACE)

set(EOM_GEN_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# eom_gen_library(NAME folder SOURCES... [DEPENDS lib...])
function(eom_gen_library name folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${EOM_GEN_DIR}/${folder}/)
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${EOM_GEN_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} eom_ginac)
  target_compile_options(${name} PRIVATE -Wall -Wextra ${EOM_GEN_OPT})
endfunction()

# -O2, not the Release -O3, and no alignment padding: the generator's time is GiNaC's and the
# DAG's pointer chasing, which -O3's extra inlining and unrolling and aligned branch targets do not
# speed up, while a small model's run is mostly the fetching of code it runs once, which they
# enlarge. Interleaved runs (M, f and rhs): 1 link 6-10 % faster for each of the two, 2 to 30 links
# and the 3-D pendulum level or faster (bench/README.md).
set(EOM_GEN_OPT $<$<CONFIG:Release>:-O2 -falign-functions=1 -falign-jumps=1 -falign-loops=1 -falign-labels=1>)

eom_gen_library(eom_lang lang SOURCES lexer.cpp parser.cpp c_names.cpp tex_names.cpp)
eom_gen_library(eom_symbolic symbolic SOURCES builtin_functions.cpp dependence.cpp functions.cpp mechanical_functions.cpp scope.cpp
                derivative.cpp inverse_blocks.cpp matrix_ops.cpp DEPENDS eom_lang)
# the runtime's header holds the one definition of the numeric kinematic solve's pivot threshold
target_include_directories(eom_symbolic PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
eom_gen_library(eom_model model SOURCES shared_declarations.cpp ode_model.cpp chain.cpp mech_model.cpp operating_point.cpp skeleton.cpp units.cpp DEPENDS eom_symbolic)
# check/expect_check (on symbolic/ only) below mechanics: its term-magnitude zero test at a point
# is the one the linear blocks' solve decides a pivot's zero by (mechanics/linear_blocks.cpp)
eom_gen_library(eom_expect check SOURCES expect_check.cpp DEPENDS eom_symbolic)
eom_gen_library(eom_mechanics mechanics SOURCES kinematics.cpp lagrange.cpp kane.cpp linear_blocks.cpp newton_euler.cpp DEPENDS eom_model eom_expect)
eom_gen_library(eom_check check SOURCES expects.cpp identity_proof.cpp parameter_signs.cpp routh.cpp DEPENDS eom_mechanics)
eom_gen_library(eom_ir ir SOURCES dag.cpp dag_jacobians.cpp expanded_form.cpp DEPENDS eom_symbolic)
eom_gen_library(eom_emit emit SOURCES c_printer.cpp function_splitter.cpp print_context.cpp line_wrap.cpp emission_dag.cpp ldlt.cpp articulated.cpp articulated_jacobian.cpp articulated_loops.cpp articulated_mass.cpp spelling.cpp templates.cpp emit.cpp operating_point_shift.cpp
                DEPENDS eom_ir eom_mechanics)
eom_gen_library(eom_output output SOURCES output_files.cpp)
eom_gen_library(eom_rk rk SOURCES tableau_file.cpp stability.cpp stability_plot.cpp erk_kernels.cpp DEPENDS eom_output)
# the runtime's tableaus are the one definition of every method's coefficients
target_compile_definitions(eom_rk PRIVATE EOM_TABLEAUS_DEFAULT="${PROJECT_SOURCE_DIR}/runtime/tableaus.txt")
eom_gen_library(eom_app app SOURCES pipeline.cpp DEPENDS eom_check eom_emit eom_output eom_rk)
# Eigen (Debian's libeigen3-dev, header-only): the eigenvalues of the linearization
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
eom_gen_library(eom_linearize linearize SOURCES dag_values.cpp linearization.cpp spectrum.cpp exact_verdict.cpp latex_report.cpp linearize_command.cpp
                DEPENDS eom_check eom_emit eom_output Eigen3::Eigen)
eom_gen_library(eom_tex tex SOURCES tex_printer.cpp latex_document.cpp latex_command.cpp DEPENDS eom_linearize)

add_executable(eomgen app/main.cpp app/data_dir.cpp)
# where eomgen looks for its templates without --templates (app/data_dir.h)
file(RELATIVE_PATH _eom_templates_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/eomgen/templates)
set_source_files_properties(app/data_dir.cpp PROPERTIES COMPILE_DEFINITIONS
  "EOM_TEMPLATES_FROM_BINDIR=\"${_eom_templates_from_bindir}\";EOM_SOURCE_TEMPLATES=\"${PROJECT_SOURCE_DIR}/templates\"")
target_link_libraries(eomgen PRIVATE eom_app eom_linearize eom_tex)
target_compile_options(eomgen PRIVATE -Wall -Wextra ${EOM_GEN_OPT})
# GiNaC and CLN are linked statically when their archives are installed (Debian's libginac-dev
# and libcln-dev ship them): a dynamic GiNaC costs the loader thousands of relocations and the
# first call of every function a symbol lookup, which is most of what a small model takes
# (bench/README.md). -DEOM_STATIC_GINAC=OFF links the shared libraries.
option(EOM_STATIC_GINAC "link GiNaC and CLN statically when their archives exist" ON)
find_library(EOM_GINAC_ARCHIVE NAMES libginac.a)
find_library(EOM_CLN_ARCHIVE NAMES libcln.a)
find_library(EOM_GMP_LIBRARY NAMES gmp)
# Beyond that, eomgen is linked fully statically (libstdc++, libc, libm and GMP too) when the
# toolchain can and no sanitizer is on (ASan needs the dynamic loader): the loader then has no
# relocations or symbol look-ups left to do, and the library code a run touches sits in one
# image. Measured on a 1-link model: M, f and rhs 17-21 % faster, a whole run 12.6 -> 8.0 ms; 30
# links level (bench/README.md). -DEOM_STATIC_EOMGEN=OFF keeps libc and libstdc++ shared.
option(EOM_STATIC_EOMGEN "link eomgen fully statically when the toolchain can" ON)
option(EOM_LLD "link the static eomgen with lld when the compiler driver can (see below)" ON)
find_library(EOM_GMP_ARCHIVE NAMES libgmp.a)
if(EOM_STATIC_GINAC AND EOM_GINAC_ARCHIVE AND EOM_CLN_ARCHIVE AND EOM_GMP_LIBRARY)
  set(_eom_gmp ${EOM_GMP_LIBRARY})
  if(EOM_STATIC_EOMGEN AND NOT EOM_SANITIZE AND EOM_GMP_ARCHIVE)
    include(CheckCXXSourceCompiles)
    # a program that needs libstdc++, linked the way eomgen would be
    set(_eom_link_probe "#include <string>
int main() { std::string s(\"x\"); return static_cast<int>(s.size()) - 1; }")
    set(CMAKE_REQUIRED_LINK_OPTIONS -static)
    check_cxx_source_compiles("${_eom_link_probe}" EOM_CAN_LINK_STATIC)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    if(EOM_CAN_LINK_STATIC)
      target_link_options(eomgen PRIVATE -static)
      set(_eom_gmp ${EOM_GMP_ARCHIVE})
      # GNU ld gathers every archive's .text.unlikely, .text.startup and .text.hot sections into
      # regions of their own; lld keeps each next to the rest of its object. In a small model's run
      # the "unlikely" code of GiNaC, CLN and libstdc++ (first-use initialization, mostly) runs once,
      # and fetching it from its own region is what the difference costs: M, f and rhs of a 1-link
      # model 15-20 % faster with lld, 10 and 30 links level (bench/README.md). The lld package is
      # in scripts/install-deps.sh; without it, the default linker. -DEOM_LLD=OFF forces that.
      if(EOM_LLD)
        set(CMAKE_REQUIRED_LINK_OPTIONS -static -fuse-ld=lld)
        check_cxx_source_compiles("${_eom_link_probe}" EOM_CAN_LINK_STATIC_LLD)
        unset(CMAKE_REQUIRED_LINK_OPTIONS)
        if(EOM_CAN_LINK_STATIC_LLD)
          target_link_options(eomgen PRIVATE -fuse-ld=lld)
        endif()
      endif()
    endif()
  endif()
  target_include_directories(eom_ginac INTERFACE ${GINAC_INCLUDE_DIRS})
  target_compile_options(eom_ginac INTERFACE ${GINAC_CFLAGS_OTHER})
  target_link_libraries(eom_ginac INTERFACE ${EOM_GINAC_ARCHIVE} ${EOM_CLN_ARCHIVE} ${_eom_gmp})
else()
  target_link_libraries(eom_ginac INTERFACE PkgConfig::GINAC)
endif()
