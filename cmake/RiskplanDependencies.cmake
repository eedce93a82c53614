# Finds every dependency; a missing one stops the configuration with the Debian package to install.
macro(riskplan_require name package)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "riskplan needs ${name}: install the Debian package '${package}' "
                        "(sudo apt-get install ${package}), or run ./scripts/setup.sh")
  endif()
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
riskplan_require(Eigen3 libeigen3-dev)
find_package(CLI11 QUIET)
riskplan_require(CLI11 libcli11-dev)

if(RISKPLAN_BUILD_TESTS)
  find_package(GTest QUIET)
  riskplan_require(GTest "libgtest-dev libgmock-dev")
endif()
if(RISKPLAN_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  riskplan_require(benchmark libbenchmark-dev)
endif()
