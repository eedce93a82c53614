# Runs `riskplan fly` once and checks the outcome; used by tests/sim/tests.cmake.
#   cmake -DCLI=<riskplan> -DARGS=<args joined by "@@"> -DDIR=<output folder>
#         -DEXPECT=<exit code> [-DREGEX=<regex stdout + stderr must match>]
#         [-DFILES=<files joined by "@@" that DIR must hold>] -P run_fly.cmake
# DIR and DIR.tmp are removed first. Without FILES, neither may exist after the run (bad input
# writes nothing); DIR.tmp must never remain.
cmake_minimum_required(VERSION 3.22)

string(REPLACE "@@" ";" args "${ARGS}")
file(REMOVE_RECURSE "${DIR}" "${DIR}.tmp")
execute_process(COMMAND "${CLI}" ${args} --out "${DIR}" --no-progress
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
message(STATUS "riskplan ${args} --out ${DIR}\nexit status ${code}\n--- stdout ---\n${out}--- stderr ---\n${err}")

set(failures)
if(NOT code EQUAL EXPECT)
  list(APPEND failures "expected exit status ${EXPECT}, got ${code}")
endif()
if(DEFINED REGEX AND NOT REGEX STREQUAL "" AND NOT all MATCHES "${REGEX}")
  list(APPEND failures "output does not match '${REGEX}'")
endif()
if(EXISTS "${DIR}.tmp")
  list(APPEND failures "${DIR}.tmp was left behind")
endif()
if(FILES)
  string(REPLACE "@@" ";" files "${FILES}")
  foreach(f ${files})
    if(NOT EXISTS "${DIR}/${f}")
      list(APPEND failures "${DIR}/${f} was not written")
    endif()
  endforeach()
elseif(EXISTS "${DIR}")
  list(APPEND failures "${DIR} exists after a failed run")
endif()

if(failures)
  string(JOIN "\n  " msg ${failures})
  message(FATAL_ERROR "FAILED:\n  ${msg}")
endif()
