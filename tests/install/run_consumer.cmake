# cmake -P script behind the install test (tests/install/tests.cmake). Inputs: RISKPLAN_BINARY_DIR,
# WORK_DIR, CONSUMER_SOURCE_DIR, CONFIG, GENERATOR, CXX_COMPILER, CXX_FLAGS, LINK_FLAGS.
# Every step starts from an empty WORK_DIR, so a stale prefix cannot make it pass.
cmake_minimum_required(VERSION 3.22)

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
if(NOT CONFIG)
  set(CONFIG Release)
endif()

function(step name)
  message(STATUS "install test: ${name}: ${ARGN}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${name} failed (${rc})")
  endif()
endfunction()

step("install" ${CMAKE_COMMAND} --install ${RISKPLAN_BINARY_DIR} --prefix ${prefix} --config ${CONFIG})

# The package files land in <libdir>/cmake/riskplan (libdir is lib, or lib/<multiarch> for /usr).
foreach(f riskplanConfig.cmake riskplanConfigVersion.cmake riskplanTargets.cmake)
  file(GLOB_RECURSE found ${prefix}/*/cmake/riskplan/${f})
  if(NOT found)
    message(FATAL_ERROR "install test: ${f} was not installed below ${prefix}")
  endif()
endforeach()
foreach(f include/riskplan/planners/best_first_search.h include/riskplan/planners/internal/open_list.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install test: ${prefix}/${f} was not installed")
  endif()
endforeach()

# Only the prefix may supply riskplan: no package registry, no source tree on the include path.
step("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${consumer_build}
  -G ${GENERATOR}
  -DCMAKE_BUILD_TYPE=${CONFIG}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DCMAKE_CXX_FLAGS=${CXX_FLAGS}
  -DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}
  -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
step("build consumer" ${CMAKE_COMMAND} --build ${consumer_build} --config ${CONFIG})

find_program(consumer riskplan_consumer PATHS ${consumer_build} ${consumer_build}/${CONFIG}
             NO_DEFAULT_PATH REQUIRED)
step("run consumer" ${consumer})
