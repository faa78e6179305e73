# eom_runtime_float (eomgen::runtime_float): the runtime of eom_runtime compiled with eom_real =
# float (EOM_REAL_IS_FLOAT, runtime/eom_config.h), for models emitted with eomgen --real float.
# The definition is public: whatever links it sees the same eom_real.
include(${CMAKE_CURRENT_LIST_DIR}/copy_target.cmake)
option(EOM_RUNTIME_FLOAT "build eomgen::runtime_float, the runtime with eom_real = float" ON)
if(EOM_RUNTIME_FLOAT)
  eom_copy_target(eom_runtime eom_runtime_float STATIC)
  target_compile_definitions(eom_runtime_float PUBLIC EOM_REAL_IS_FLOAT)
endif()
