# A project outside riskplan that uses its installed package; built and run by the install test
# (tests/install/tests.cmake). Configure with -DCMAKE_PREFIX_PATH=<riskplan install prefix>.
cmake_minimum_required(VERSION 3.22)
project(riskplan_consumer LANGUAGES CXX)

find_package(riskplan 0.1 REQUIRED)

add_executable(riskplan_consumer main.cc)
target_link_libraries(riskplan_consumer PRIVATE riskplan::planners)
# Every other installed module is linked too: its imported target must resolve, with the
# third-party targets it names (riskplan::octomap, PkgConfig::BULLET, Ceres::ceres, ...) found by
# riskplanConfig.cmake, or this configure step fails.
foreach(module core flightlog maps sim navigation calibration framework experiments)
  if(TARGET riskplan::${module})
    message(STATUS "riskplan_consumer: also linking riskplan::${module}")
    target_link_libraries(riskplan_consumer PRIVATE riskplan::${module})
  endif()
endforeach()
