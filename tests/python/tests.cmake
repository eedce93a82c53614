# The Python module's pytest tests (included by tests/CMakeLists.txt), one ctest per test file,
# run by the interpreter the module was built for (Debian's /usr/bin/python3 with python3-pytest)
# against build/python and the riskplan binary of the same build. `ctest -L python` runs them.
if(NOT TARGET riskplan_python OR NOT TARGET riskplan)
  return()
endif()

file(GLOB _riskplan_pytest_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.py)
if(NOT _riskplan_pytest_files)
  message(FATAL_ERROR "tests/python holds no test_*.py file")
endif()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pytest)
foreach(file IN LISTS _riskplan_pytest_files)
  get_filename_component(name ${file} NAME_WE)
  # -p no:cacheprovider: no .pytest_cache in the source tree. pytest exits 5 when it collects no
  # test; that counts as a failure here like any other non-zero status.
  add_test(NAME python.${name}
           COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest/${name} ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_LIST_DIR})
  set_tests_properties(python.${name} PROPERTIES
    LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RISKPLAN_CLI=$<TARGET_FILE:riskplan>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
