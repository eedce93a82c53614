# The Python module `riskplan` (python/README.md): pybind11 bindings of planners/ and maps/ in
# riskplan/_core.so, next to the pure-Python parts (riskplan/*.py), for Debian's /usr/bin/python3
# (the interpreter with numpy and matplotlib; a `python3` earlier on PATH may be another one).
#
# RISKPLAN_BUILD_PYTHON is on by default when Debian's pybind11 (pybind11-dev) and the Python
# headers are found, and off in sanitizer builds: an ASan-instrumented extension cannot be loaded
# into an interpreter that is not. The build tree's package is build/python/riskplan
# (PYTHONPATH=build/python); `cmake --install` puts it under RISKPLAN_PYTHON_INSTALL_DIR.
if(EXISTS /usr/bin/python3 AND NOT DEFINED PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python module is built for")
endif()
set(_riskplan_python_default OFF)
if(NOT RISKPLAN_SANITIZE)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(_riskplan_python_default ON)
  endif()
endif()
option(RISKPLAN_BUILD_PYTHON "Build the Python module riskplan (needs pybind11-dev)"
       ${_riskplan_python_default})
if(NOT RISKPLAN_BUILD_PYTHON)
  if(RISKPLAN_SANITIZE)
    message(STATUS "riskplan: Python module off (not built under RISKPLAN_SANITIZE)")
  else()
    message(STATUS "riskplan: Python module off (RISKPLAN_BUILD_PYTHON; needs pybind11-dev, python3-dev)")
  endif()
  return()
endif()
if(RISKPLAN_SANITIZE)
  message(FATAL_ERROR "RISKPLAN_BUILD_PYTHON does not work with RISKPLAN_SANITIZE (an instrumented "
                      "extension cannot load into /usr/bin/python3): pass -DRISKPLAN_BUILD_PYTHON=OFF")
endif()
if(NOT pybind11_FOUND)
  find_package(pybind11 2.6 CONFIG)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "RISKPLAN_BUILD_PYTHON needs pybind11: install the Debian packages "
                        "pybind11-dev python3-dev (or pass -DRISKPLAN_BUILD_PYTHON=OFF)")
  endif()
endif()
if(NOT TARGET riskplan::maps)
  message(FATAL_ERROR "RISKPLAN_BUILD_PYTHON needs the maps module (OctoMap)")
endif()

# The static libraries the extension links must be position independent.
set_target_properties(riskplan_core riskplan_planners riskplan_maps PROPERTIES
  POSITION_INDEPENDENT_CODE ON)

set(RISKPLAN_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/riskplan)
file(GLOB _riskplan_binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# NO_EXTRAS: no link-time optimisation (minutes of serial linking on a small machine).
pybind11_add_module(riskplan_python NO_EXTRAS ${_riskplan_binding_sources})
target_link_libraries(riskplan_python PRIVATE riskplan::planners riskplan::maps)
set_target_properties(riskplan_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${RISKPLAN_PYTHON_PACKAGE_DIR})

# The pure-Python files are copied next to the extension at build time.
file(GLOB _riskplan_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/riskplan/*.py)
set(_riskplan_python_copies)
foreach(f IN LISTS _riskplan_python_files)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${RISKPLAN_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${f} ${RISKPLAN_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND _riskplan_python_copies ${RISKPLAN_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(riskplan_python_files ALL DEPENDS ${_riskplan_python_copies})
add_dependencies(riskplan_python riskplan_python_files)

include(GNUInstallDirs)
set(RISKPLAN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the riskplan package, relative to the prefix")
install(TARGETS riskplan_python LIBRARY DESTINATION ${RISKPLAN_PYTHON_INSTALL_DIR}/riskplan)
install(FILES ${_riskplan_python_files} DESTINATION ${RISKPLAN_PYTHON_INSTALL_DIR}/riskplan)
