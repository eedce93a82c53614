# Install rules and the CMake package config. Included at the end of the top-level CMakeLists.txt,
# after every module's targets exist, so it can look at what they link.
#
#   cmake --install build --prefix P   gives
#     P/lib/libriskplan_<module>.a                        riskplan::<module> for every module built
#     P/include/riskplan/<module>/**/*.h                  #include "riskplan/core/types.h"
#     P/bin/<program>                                     executables defined in the module folders
#     P/lib/cmake/riskplan/riskplanConfig.cmake (+ version file, riskplanTargets.cmake)
#
# A consumer does find_package(riskplan REQUIRED) and links riskplan::planners etc.; the config
# finds the third-party packages the installed targets need (find_dependency), nothing more.
# tests/install/ checks all of this end to end.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RISKPLAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/riskplan)
# The headers' folder; the module targets' $<INSTALL_INTERFACE:include> is its parent, since every
# include names the riskplan/ prefix (cmake/RiskplanIncludes.cmake).
set(RISKPLAN_INSTALL_INCLUDEDIR include/riskplan)

# The in-project library targets a target links (directly), aliases resolved. Link items can be
# plain names, "::@(dir)" scope markers (target_link_libraries from another folder) or generator
# expressions such as $<LINK_ONLY:x>; only plain names of non-imported library targets count.
function(_riskplan_linked_project_libraries target out)
  set(result)
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(items ${target} ${property})
    if(NOT items)
      continue()
    endif()
    foreach(item IN LISTS items)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
      if(item MATCHES "^::@" OR item MATCHES "[$<>]" OR NOT TARGET "${item}")
        continue()
      endif()
      get_target_property(aliased "${item}" ALIASED_TARGET)
      if(aliased)
        set(item ${aliased})
      endif()
      get_target_property(imported "${item}" IMPORTED)
      get_target_property(type "${item}" TYPE)
      if(NOT imported AND type MATCHES "LIBRARY$")
        list(APPEND result ${item})
      endif()
    endforeach()
  endforeach()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

# Every target defined in a folder and its subfolders.
function(_riskplan_targets_in_directory dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _riskplan_targets_in_directory(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# The exported libraries: riskplan_<module> for each module that exists, plus any in-project
# library they link (a module's helper library must be exported too, or install(EXPORT) fails).
set(_riskplan_exported)
set(_riskplan_worklist)
set(_riskplan_installed_modules)
foreach(module IN LISTS RISKPLAN_MODULES)
  if(TARGET riskplan_${module})
    list(APPEND _riskplan_worklist riskplan_${module})
    list(APPEND _riskplan_installed_modules ${module})
  endif()
endforeach()
while(_riskplan_worklist)
  list(POP_FRONT _riskplan_worklist _target)
  if(_target IN_LIST _riskplan_exported)
    continue()
  endif()
  list(APPEND _riskplan_exported ${_target})
  _riskplan_linked_project_libraries(${_target} _linked)
  list(APPEND _riskplan_worklist ${_linked})
endwhile()

if(_riskplan_exported)
  install(TARGETS ${_riskplan_exported}
    EXPORT riskplanTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Headers keep their in-tree path below include/riskplan: planners/*.h, planners/internal/*.h, ...
foreach(module IN LISTS _riskplan_installed_modules)
  file(GLOB_RECURSE _headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
       ${PROJECT_SOURCE_DIR}/${module}/*.h)
  foreach(header IN LISTS _headers)
    get_filename_component(_dir ${header} DIRECTORY)
    install(FILES ${PROJECT_SOURCE_DIR}/${header} DESTINATION ${RISKPLAN_INSTALL_INCLUDEDIR}/${_dir})
  endforeach()
endforeach()

# Programs (the riskplan CLI, experiment drivers) defined in the module folders.
foreach(module IN LISTS RISKPLAN_MODULES ITEMS cli)
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt)
    continue()
  endif()
  _riskplan_targets_in_directory(${PROJECT_SOURCE_DIR}/${module} _targets)
  foreach(_target IN LISTS _targets)
    get_target_property(_type ${_target} TYPE)
    if(_type STREQUAL "EXECUTABLE")
      install(TARGETS ${_target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    endif()
  endforeach()
endforeach()

# The plot scripts and the bundled MovingAI maps the CLI uses: an installed riskplan finds them in
# <prefix>/share/riskplan from its own location, <prefix>/bin/riskplan (framework/plot_runner.h).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/plots/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/riskplan/plots
  FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/movingai/2d/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/riskplan/data/movingai/2d)
install(FILES ${PROJECT_SOURCE_DIR}/tests/data/movingai/SOURCE.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/riskplan/data/movingai)

# find_dependency lines for the third-party targets the exported libraries link. Static libraries
# export their PRIVATE dependencies too ($<LINK_ONLY:...>), so every link item is scanned.
set(_riskplan_links)
foreach(_target IN LISTS _riskplan_exported)
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(_items ${_target} ${property})
    if(_items)
      list(APPEND _riskplan_links ${_items})
    endif()
  endforeach()
endforeach()
string(JOIN ";" _riskplan_links ${_riskplan_links})
set(RISKPLAN_CONFIG_DEPENDENCIES "")
macro(_riskplan_config_dependency regex code)
  if(_riskplan_links MATCHES "${regex}")
    string(APPEND RISKPLAN_CONFIG_DEPENDENCIES "${code}\n")
  endif()
endmacro()
_riskplan_config_dependency("Threads::" "find_dependency(Threads)")
_riskplan_config_dependency("Eigen3::" "find_dependency(Eigen3 3.3 NO_MODULE)")
_riskplan_config_dependency("yaml-cpp" "find_dependency(yaml-cpp)")
_riskplan_config_dependency("CLI11::" "find_dependency(CLI11)")
_riskplan_config_dependency("Ceres::" "find_dependency(Ceres)")
_riskplan_config_dependency("(^|[;:<])octom(ap|ath)" [=[
riskplan_find_octomap()
if(NOT octomap_FOUND)
  set(riskplan_FOUND FALSE)
  set(riskplan_NOT_FOUND_MESSAGE "riskplan needs octomap: install the Debian package liboctomap-dev")
  return()
endif()]=])
_riskplan_config_dependency("PkgConfig::BULLET|riskplan::bullet" [=[
riskplan_find_bullet()
if(NOT BULLET_FOUND)
  set(riskplan_FOUND FALSE)
  set(riskplan_NOT_FOUND_MESSAGE "riskplan needs Bullet: install the Debian packages libbullet-dev pkg-config")
  return()
endif()]=])

configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/riskplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/riskplanConfig.cmake
  INSTALL_DESTINATION ${RISKPLAN_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/riskplanConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/riskplanConfig.cmake
  ${PROJECT_BINARY_DIR}/riskplanConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/RiskplanImportedTargets.cmake
  DESTINATION ${RISKPLAN_INSTALL_CMAKEDIR})
if(_riskplan_exported)
  install(EXPORT riskplanTargets
    NAMESPACE riskplan::
    FILE riskplanTargets.cmake
    DESTINATION ${RISKPLAN_INSTALL_CMAKEDIR})
endif()
