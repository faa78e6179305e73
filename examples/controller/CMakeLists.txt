# An out-of-tree project on eomgen: controller.c holds the cart-pole of cartpole.def upright.
# With an installed eomgen:   cmake -S . -B build -DCMAKE_PREFIX_PATH=/eomgen/prefix
# With an eomgen checkout:    cmake -S . -B build -DEOMGEN_SOURCE_DIR=/path/to/eomgen
cmake_minimum_required(VERSION 3.18)
project(eomgen_controller_example C)

set(EOMGEN_SOURCE_DIR "" CACHE PATH "an eomgen source checkout to build with, instead of an installed eomgen")
if(EOMGEN_SOURCE_DIR)
  add_subdirectory(${EOMGEN_SOURCE_DIR} eomgen EXCLUDE_FROM_ALL)
else()
  find_package(eomgen 0.1 REQUIRED)
endif()

set(CONTROLLER_REAL double CACHE STRING "the real type of the model and the runtime: double or float")
add_executable(controller controller.c)
# cartpole.c and cartpole.h are generated at build time, again whenever cartpole.def changes.
eomgen_add_models(TARGET controller MODELS cartpole.def REAL ${CONTROLLER_REAL})
target_link_libraries(controller PRIVATE m)

enable_testing()
add_test(NAME controller_settles COMMAND controller)
