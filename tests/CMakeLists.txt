# ctest suite. Each area keeps its own file so that they can change independently.
include(${CMAKE_CURRENT_SOURCE_DIR}/generator.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/runtime.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/mech.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gen/expect_check.cmake)
