# End-to-end tests of `riskplan calibrate` (experiments/cli/calibrate_command.cc): synthetic
# records are written, fitted and turned into YAML; bad inputs give their exit codes and no file.
# Registered only when the riskplan binary and the calibration library are part of the build.
if(TARGET riskplan AND TARGET riskplan::calibration AND
   EXISTS ${PROJECT_SOURCE_DIR}/experiments/cli/calibrate_command.cc)
  set(_dir ${PROJECT_BINARY_DIR}/calibrate-test)
  set(_data ${CMAKE_CURRENT_LIST_DIR}/data)
  file(MAKE_DIRECTORY ${_dir})
  add_test(NAME calibrate.WritesSyntheticRecords
    COMMAND riskplan calibrate --write-synthetic ${_dir}/synthetic.csv --seed 3 --bands 0,10,20)
  set_tests_properties(calibrate.WritesSyntheticRecords PROPERTIES
    FIXTURES_SETUP calibrate_records PASS_REGULAR_EXPRESSION "wrote .*synthetic.csv")
  add_test(NAME calibrate.FitsAndWritesYaml
    COMMAND riskplan calibrate --logs ${_dir}/synthetic.csv --out ${_dir}/fitted.yaml
            --bands 0,10,20 --no-plot)
  set_tests_properties(calibrate.FitsAndWritesYaml PROPERTIES
    FIXTURES_REQUIRED calibrate_records
    PASS_REGULAR_EXPRESSION "neighbour_risk +estimated.*wrote .*fitted.yaml")
  add_test(NAME calibrate.NoCrashesExitsOneAndWritesNothing
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "rm -f '${_dir}/none.yaml'; $<TARGET_FILE:riskplan> calibrate --logs '${_data}/no_crash.csv' --out '${_dir}/none.yaml'; rc=$?; test $rc -eq 1 && test ! -e '${_dir}/none.yaml'")
  add_test(NAME calibrate.UnknownVersionExitsTwo
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "$<TARGET_FILE:riskplan> calibrate --logs '${_data}/version2.csv' --out '${_dir}/v2.yaml' 2>&1 | grep -q 'format version 2 is not supported'; $<TARGET_FILE:riskplan> calibrate --logs '${_data}/version2.csv' --out '${_dir}/v2.yaml'; test $? -eq 2 && test ! -e '${_dir}/v2.yaml'")
  set_tests_properties(calibrate.WritesSyntheticRecords calibrate.FitsAndWritesYaml
    calibrate.NoCrashesExitsOneAndWritesNothing calibrate.UnknownVersionExitsTwo
    PROPERTIES LABELS calibration)
  unset(_dir)
  unset(_data)
endif()
