# The libFuzzer target of the generator (docs/generator.md, "Fuzzing"). A project of its own: libFuzzer needs
# clang, while the rest of the tree builds with the default compiler; GiNaC and CLN are the
# system's (built with gcc, linked alike through libstdc++).
cmake_minimum_required(VERSION 3.18)
project(eomgen_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz target needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++")
endif()
get_filename_component(EOM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
# every generator source but eomgen's main()
file(GLOB_RECURSE EOM_GEN_SOURCES CONFIGURE_DEPENDS ${EOM_ROOT}/gen/*.cpp)
list(REMOVE_ITEM EOM_GEN_SOURCES ${EOM_ROOT}/gen/app/main.cpp)
# nor those of eomgen linearize and eomgen latex (gen/linearize, which needs Eigen, and gen/tex,
# which uses it): the fuzzed pipeline generates
list(FILTER EOM_GEN_SOURCES EXCLUDE REGEX "/gen/(linearize|tex)/")
add_executable(fuzz_generator fuzz_generator.cpp ${EOM_GEN_SOURCES})
target_include_directories(fuzz_generator PRIVATE ${EOM_ROOT}/gen ${EOM_ROOT}/runtime)
target_compile_definitions(fuzz_generator PRIVATE EOM_FUZZ_TEMPLATES="${EOM_ROOT}/templates"
  EOM_FUZZ_RUNTIME="${EOM_ROOT}/runtime" EOM_TABLEAUS_DEFAULT="${EOM_ROOT}/runtime/tableaus.txt")
set(_san -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(fuzz_generator PRIVATE -O1 -g ${_san})
target_link_options(fuzz_generator PRIVATE ${_san})
target_link_libraries(fuzz_generator PRIVATE PkgConfig::GINAC)
