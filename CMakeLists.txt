cmake_minimum_required(VERSION 3.18)
project(eomgen VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(EOM_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(EOM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# A prebuilt eomgen (one for the host when this tree is cross-compiled, or one a superproject
# already has): it is then imported instead of built, GiNaC is not needed, and neither the tests
# nor an install step are set up.
set(EOMGEN_EXECUTABLE "" CACHE FILEPATH "a prebuilt eomgen to use instead of building the generator")
if(EOMGEN_EXECUTABLE)
  add_executable(eomgen IMPORTED GLOBAL)
  set_target_properties(eomgen PROPERTIES IMPORTED_LOCATION ${EOMGEN_EXECUTABLE})
else()
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(GINAC IMPORTED_TARGET ginac cln)
  endif()
  if(NOT GINAC_FOUND)
    message(FATAL_ERROR "eomgen needs GiNaC and CLN found through pkg-config. On Debian: "
                        "apt-get install libginac-dev libcln-dev pkg-config")
  endif()
endif()

# Warnings every emitted file must compile cleanly under (tests re-check them with -Werror).
set(EOM_STRICT_C_FLAGS -Wall -Wextra -Wpedantic -Werror -Wconversion -Wdouble-promotion)

if(NOT EOMGEN_EXECUTABLE)
  add_subdirectory(gen)
endif()
include(cmake/generate.cmake)
add_subdirectory(web)
add_subdirectory(runtime)
include(cmake/install.cmake)

# The tests and benchmarks are this project's own: not built inside a superproject.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR AND NOT EOMGEN_EXECUTABLE)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
