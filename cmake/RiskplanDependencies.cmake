# Finds every third-party dependency; a missing one stops the configuration with the Debian
# package to install (scripts/run.sh and scripts/test.sh install them all: scripts/packages.txt).
#
# Targets a module links (PUBLIC or PRIVATE), by module that may use them:
#
#   target                 package                what for                      found when
#   ---------------------  ---------------------  ----------------------------  -----------------
#   riskplan::octomap      liboctomap-dev         octomap::OcTree (maps/)       maps/ or above
#   yaml-cpp               libyaml-cpp-dev        world and config files        maps/ or above
#   Eigen3::Eigen          libeigen3-dev          linear algebra                maps/ or above
#   riskplan::bullet       libbullet-dev          Bullet physics (sim/); an     sim/ or above
#                                                 alias of PkgConfig::BULLET
#   Ceres::ceres           libceres-dev           calibration fits              calibration/ or above
#   CLI11::CLI11           libcli11-dev           the command line              cli/
#   GTest::gtest, gmock    libgtest-dev           tests/ (RISKPLAN_BUILD_TESTS)
#   benchmark::benchmark   libbenchmark-dev       tests/benchmarks (RISKPLAN_BUILD_BENCHMARKS)
#
# "Or above" follows the module order core, flightlog, planners, maps, sim, navigation,
# calibration, framework, experiments, cli (the top-level CMakeLists.txt): a module may use what the modules below it use, so a dependency is looked for as
# soon as the lowest module that needs it has a CMakeLists.txt. The planners core needs none of
# them (style.md: no OctoMap, Bullet or Ceres header in the search core).
#
# The riskplan::octomap and riskplan::bullet targets are made by cmake/RiskplanImportedTargets.cmake,
# which the installed riskplanConfig.cmake also includes, so the exported targets can name them.
include(${CMAKE_CURRENT_LIST_DIR}/RiskplanImportedTargets.cmake)

macro(riskplan_require name package)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "riskplan needs ${name}: install the Debian package '${package}' "
                        "(sudo apt-get install ${package}), or run scripts/test.sh, which "
                        "installs everything in scripts/packages.txt")
  endif()
endmacro()

# RISKPLAN_NEEDS_<module>: that module or one above it is part of this build.
set(_riskplan_above FALSE)
foreach(_module cli experiments framework calibration navigation sim maps planners)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${_module}/CMakeLists.txt)
    set(_riskplan_above TRUE)
  endif()
  set(RISKPLAN_NEEDS_${_module} ${_riskplan_above})
endforeach()
unset(_riskplan_above)
unset(_module)

if(RISKPLAN_NEEDS_maps)
  riskplan_find_octomap()
  riskplan_require(octomap liboctomap-dev)
  find_package(yaml-cpp QUIET)
  riskplan_require(yaml-cpp libyaml-cpp-dev)
  find_package(Eigen3 3.3 QUIET NO_MODULE)
  riskplan_require(Eigen3 libeigen3-dev)
endif()

if(RISKPLAN_NEEDS_sim)
  # Debian's BulletConfig.cmake gives include paths relative to nothing ("include/bullet"); its
  # pkg-config file is right (design.md section 5).
  riskplan_find_bullet()
  riskplan_require(BULLET "libbullet-dev pkg-config")
endif()

if(RISKPLAN_NEEDS_calibration)
  find_package(Ceres QUIET)
  riskplan_require(Ceres libceres-dev)
endif()

if(RISKPLAN_NEEDS_cli)
  find_package(CLI11 QUIET)
  riskplan_require(CLI11 libcli11-dev)
endif()

if(RISKPLAN_BUILD_TESTS)
  find_package(GTest QUIET)
  riskplan_require(GTest "libgtest-dev libgmock-dev")
  if(NOT TARGET GTest::gmock)
    message(FATAL_ERROR "riskplan's tests need GoogleMock: install the Debian package 'libgmock-dev'")
  endif()
endif()
if(RISKPLAN_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  riskplan_require(benchmark libbenchmark-dev)
endif()
