# `cmake --install`: eomgen and its templates, the runtime (static, double and float) and its
# headers, eomsim, the user scripts, and the CMake package (find_package(eomgen): eomgen::eomgen,
# eomgen::runtime, eomgen::runtime_float, eomgen_add_models). Layout (GNUInstallDirs):
#   bin/                 eomgen, eomsim, eomsim-def, eom-plot
#   include/eomgen/      the runtime's headers
#   lib/                 libeom_runtime.a, libeom_runtime_float.a
#   lib/eomgen/          libeomsim_main.a (eomsim without models, for eomsim-def)
#   lib/cmake/eomgen/    the package
#   share/eomgen/        templates/, eom_page.html (eomsim --html)
# Also the targets a project including this one by add_subdirectory uses under the same names.
include(CMakePackageConfigHelpers)
include(${CMAKE_CURRENT_LIST_DIR}/copy_target.cmake)

set(EOMGEN_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/eomgen)
set(EOMGEN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/eomgen)
set(EOMGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/eomgen)

# The in-tree names of what the package exports, for eomgen_add_models through add_subdirectory.
add_library(eomgen::runtime ALIAS eom_runtime)
set_target_properties(eom_runtime PROPERTIES EXPORT_NAME runtime)
set(_eom_exported eom_runtime)
if(TARGET eom_runtime_float) # runtime/CMakeLists.txt
  add_library(eomgen::runtime_float ALIAS eom_runtime_float)
  set_target_properties(eom_runtime_float PROPERTIES EXPORT_NAME runtime_float)
  list(APPEND _eom_exported eom_runtime_float)
endif()
if(EOMGEN_EXECUTABLE)
  add_executable(eomgen::eomgen ALIAS eomgen) # the imported one (CMakeLists.txt)
else()
  add_executable(eomgen::eomgen ALIAS eomgen)
  set_target_properties(eomgen PROPERTIES EXPORT_NAME eomgen)
  list(APPEND _eom_exported eomgen)
endif()
set_property(GLOBAL PROPERTY EOMGEN_TEMPLATES_DIR ${PROJECT_SOURCE_DIR}/templates)
include(${CMAKE_CURRENT_LIST_DIR}/eomgen_add_models.cmake)

# Inside a superproject the install step is the superproject's choice.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_eom_top_level ON)
else()
  set(_eom_top_level OFF)
endif()
option(EOMGEN_INSTALL "set up eomgen's install step (default: when eomgen is the top-level project)" ${_eom_top_level})
if(NOT EOMGEN_INSTALL)
  return()
endif()
if(EOMGEN_EXECUTABLE)
  # A package needs an eomgen of its own: one built here.
  message(STATUS "eomgen: EOMGEN_EXECUTABLE is set, so nothing is installed")
  return()
endif()

# eomsim without models (its main program), for eomsim-def to link a user's generated models
# with; and the eomsim installed, built from it, whose --html page is the installed one.
if(TARGET eomsim)
  eom_copy_target(eomsim eomsim_main STATIC)
  get_target_property(_eomsim_defs eomsim COMPILE_DEFINITIONS)
  set(_eomsim_main_defs "")
  if(EOM_WEB_PAGE)
    set(_eomsim_main_defs EOMSIM_HTML_TEMPLATE="${CMAKE_INSTALL_FULL_DATADIR}/eomgen/eom_page.html")
    install(FILES ${EOM_WEB_PAGE} DESTINATION ${EOMGEN_INSTALL_DATADIR})
  endif()
  set_target_properties(eomsim_main PROPERTIES COMPILE_DEFINITIONS "${_eomsim_main_defs}")
  if(TARGET eom_web_page)
    add_dependencies(eomsim_main eom_web_page)
  endif()
  add_executable(eomsim_installed ${CMAKE_CURRENT_LIST_DIR}/empty.c)
  target_link_libraries(eomsim_installed PRIVATE eomsim_main eom_generated eom_runtime)
  set_target_properties(eomsim_installed PROPERTIES OUTPUT_NAME eomsim
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/install-programs)
  install(TARGETS eomsim_installed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(TARGETS eomsim_main ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}/eomgen)
endif()

install(TARGETS ${_eom_exported} EXPORT eomgenTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${EOMGEN_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/ DESTINATION ${EOMGEN_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "eom_*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${EOMGEN_INSTALL_DATADIR}/templates)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/eom-plot DESTINATION ${CMAKE_INSTALL_BINDIR})

# eomsim-def installed knows the layout it was installed with: the one line that says so is
# filled in here (scripts/eomsim-def, "installed_layout=").
file(READ ${PROJECT_SOURCE_DIR}/scripts/eomsim-def _eomsim_def)
string(REPLACE "\ninstalled_layout=\n"
       "\ninstalled_layout=${CMAKE_INSTALL_BINDIR}:${CMAKE_INSTALL_LIBDIR}:${EOMGEN_INSTALL_INCLUDEDIR}:${EOMGEN_INSTALL_DATADIR}\n"
       _eomsim_def_installed "${_eomsim_def}")
if(_eomsim_def_installed STREQUAL _eomsim_def)
  message(FATAL_ERROR "scripts/eomsim-def has no line 'installed_layout=' to fill in")
endif()
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/install-programs/eomsim-def CONTENT "${_eomsim_def_installed}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/eomsim-def)
install(PROGRAMS ${PROJECT_BINARY_DIR}/install-programs/eomsim-def DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT eomgenTargets NAMESPACE eomgen:: DESTINATION ${EOMGEN_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/eomgenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/eomgenConfig.cmake
  INSTALL_DESTINATION ${EOMGEN_INSTALL_CMAKEDIR}
  PATH_VARS EOMGEN_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/eomgenConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/eomgenConfig.cmake ${PROJECT_BINARY_DIR}/eomgenConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/eomgen_add_models.cmake
        DESTINATION ${EOMGEN_INSTALL_CMAKEDIR})
