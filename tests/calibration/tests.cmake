# End-to-end tests of `riskplan calibrate` (cli/calibrate_command.cc): synthetic
# records are written, fitted and turned into YAML; bad inputs give their exit codes and no file.
# Registered only when the riskplan binary and the calibration library are part of the build.
if(TARGET riskplan AND TARGET riskplan::calibration AND
   EXISTS ${PROJECT_SOURCE_DIR}/cli/calibrate_command.cc)
  set(_dir ${PROJECT_BINARY_DIR}/calibrate-test)
  set(_data ${CMAKE_CURRENT_LIST_DIR}/data)
  file(MAKE_DIRECTORY ${_dir})
  add_test(NAME calibrate.WritesSyntheticRecords
    COMMAND riskplan calibrate --write-synthetic ${_dir}/synthetic.csv --seed 3 --bands 0,10,20)
  set_tests_properties(calibrate.WritesSyntheticRecords PROPERTIES
    FIXTURES_SETUP calibrate_records PASS_REGULAR_EXPRESSION "wrote .*synthetic.csv")
  add_test(NAME calibrate.FitsAndWritesYaml
    COMMAND riskplan calibrate --logs ${_dir}/synthetic.csv --out ${_dir}/fitted.yaml
            --bands 0,10,20 --no-plot --model default)
  set_tests_properties(calibrate.FitsAndWritesYaml PROPERTIES
    FIXTURES_REQUIRED calibrate_records
    PASS_REGULAR_EXPRESSION "neighbour_risk +estimated.*wrote .*fitted.yaml")
  # The reliability plot (experiments/plots/plot_reliability.py), with Debian's matplotlib.
  execute_process(COMMAND /usr/bin/python3 -c "import matplotlib"
                  RESULT_VARIABLE _matplotlib_missing OUTPUT_QUIET ERROR_QUIET)
  if(NOT _matplotlib_missing)
    add_test(NAME calibrate.DrawsTheReliabilityPlot
      COMMAND ${CMAKE_COMMAND} -E env sh -c
        "rm -f '${_dir}/plotted.reliability.png' && $<TARGET_FILE:riskplan> calibrate --logs '${_dir}/synthetic.csv' --out '${_dir}/plotted.yaml' --bands 0,10,20 --model default && test -s '${_dir}/plotted.reliability.png'")
    set_tests_properties(calibrate.DrawsTheReliabilityPlot PROPERTIES
      FIXTURES_REQUIRED calibrate_records LABELS calibration)
  endif()
  add_test(NAME calibrate.NoCrashesExitsOneAndWritesNothing
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "rm -f '${_dir}/none.yaml'; $<TARGET_FILE:riskplan> calibrate --logs '${_data}/no_crash.csv' --out '${_dir}/none.yaml'; rc=$?; test $rc -eq 1 && test ! -e '${_dir}/none.yaml'")
  add_test(NAME calibrate.UnknownVersionExitsTwo
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "$<TARGET_FILE:riskplan> calibrate --logs '${_data}/version2.csv' --out '${_dir}/v2.yaml' 2>&1 | grep -q 'format version 2 is not supported'; $<TARGET_FILE:riskplan> calibrate --logs '${_data}/version2.csv' --out '${_dir}/v2.yaml'; test $? -eq 2 && test ! -e '${_dir}/v2.yaml'")
  # An empty file (no magic line, no CSV header) is bad input: exit 2, nothing written.
  add_test(NAME calibrate.EmptyFileExitsTwo
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "rm -f '${_dir}/empty.yaml'; : > '${_dir}/empty.log'; $<TARGET_FILE:riskplan> calibrate --logs '${_dir}/empty.log' --out '${_dir}/empty.yaml' > '${_dir}/empty.out' 2>&1; rc=$?; cat '${_dir}/empty.out'; test $rc -eq 2 && grep -q 'empty.log' '${_dir}/empty.out' && test ! -e '${_dir}/empty.yaml'")
  # --model logistic cannot be written (no planner form): exit 2 before anything is read.
  add_test(NAME calibrate.LogisticCannotBeWritten
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "$<TARGET_FILE:riskplan> calibrate --logs '${_data}/no_crash.csv' --out '${_dir}/l.yaml' --model logistic 2>&1 | grep -q 'no logistic form'; $<TARGET_FILE:riskplan> calibrate --logs '${_data}/no_crash.csv' --out '${_dir}/l.yaml' --model logistic; test $? -eq 2 && test ! -e '${_dir}/l.yaml'")
  # riskplan fly --risk-params: the fitted p_n and prior reach the planner (the strategy line of
  # summary.txt) and the flight log's header; a malformed file names file and line, exit 2, no
  # output folder; a strategy without a risk model refuses the option.
  add_test(NAME calibrate.FlyUsesRiskParams
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "rm -rf '${_dir}/fly_ok'; $<TARGET_FILE:riskplan> fly --world two-houses --strategy smooth --goals 1 --seed 1 --camera-width 32 --camera-height 24 --no-plots --no-progress --risk-params '${_data}/fitted_ok.yaml' --out '${_dir}/fly_ok' > /dev/null && grep -q 'risk_params .*fitted_ok.yaml' '${_dir}/fly_ok/summary.txt' && grep -q 'p_n 0.05, explore penalty 0.005, prior \\[0.3 0.1 0.01\\]' '${_dir}/fly_ok/summary.txt' && grep -q 'option.strategy.neighbour_risk.0.05' '${_dir}/fly_ok/flight.log' && grep -q 'option.strategy.height_prior.probability.0.3 0.1 0.01' '${_dir}/fly_ok/flight.log'")
  add_test(NAME calibrate.FlyBadRiskParamsExitsTwo
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "rm -rf '${_dir}/fly_bad'; $<TARGET_FILE:riskplan> fly --goals 1 --risk-params '${_data}/fitted_bad.yaml' --out '${_dir}/fly_bad' > '${_dir}/fly_bad.out' 2>&1; rc=$?; cat '${_dir}/fly_bad.out'; test $rc -eq 2 && grep -q 'fitted_bad.yaml:3: height_prior' '${_dir}/fly_bad.out' && test ! -e '${_dir}/fly_bad' && test ! -e '${_dir}/fly_bad.tmp'")
  add_test(NAME calibrate.FlyRiskParamsNeedARiskStrategy
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "$<TARGET_FILE:riskplan> fly --strategy 3d --goals 1 --risk-params '${_data}/fitted_ok.yaml' --out '${_dir}/fly_3d' 2>&1 | grep -q 'uses no risk model'; $<TARGET_FILE:riskplan> fly --strategy 3d --goals 1 --risk-params '${_data}/fitted_ok.yaml' --out '${_dir}/fly_3d'; test $? -eq 2 && test ! -e '${_dir}/fly_3d'")
  # A single crash row: no estimate (too few crashes), exit 1, nothing written; without the prior
  # and with --min-crashes 1 the likelihood rises up to p_n's bound, which is not an estimate
  # either.
  add_test(NAME calibrate.SingleCrashRowExitsOneAndWritesNothing
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "rm -f '${_dir}/one.yaml'; printf 'riskplan-records,1\\nflight,occupancy,neighbourhood,unknown,altitude_in_meters,crashed\\n1,0.2,0.5,0,4.5,1\\n' > '${_dir}/one.csv'; $<TARGET_FILE:riskplan> calibrate --logs '${_dir}/one.csv' --out '${_dir}/one.yaml' --no-plot > '${_dir}/one.out' 2>&1; rc=$?; cat '${_dir}/one.out'; test $rc -eq 1 && grep -q 'too-few-crashes' '${_dir}/one.out' && test ! -e '${_dir}/one.yaml' || exit 1; for m in default planner; do $<TARGET_FILE:riskplan> calibrate --logs '${_dir}/one.csv' --out '${_dir}/one.yaml' --no-plot --min-crashes 1 --prior-log-sd 0 --model $m > '${_dir}/one.out' 2>&1; rc=$?; cat '${_dir}/one.out'; test $rc -eq 1 && grep -q 'neighbour_risk ends at its upper bound' '${_dir}/one.out' && test ! -e '${_dir}/one.yaml' || exit 1; done")
  # Model planner: 5 crashes in 8000 blind traversals at 4.5 m give a factor on the
  # 3-7 m band, the other bands keep the reference's metres, and fly accepts the file as it is,
  # with the clearance the file carries.
  add_test(NAME calibrate.PlannerFitIsFlownAsWritten
    COMMAND ${CMAKE_COMMAND} -E env sh -c
      "rm -rf '${_dir}/fly_planner' '${_dir}/planner.yaml'; awk 'BEGIN{print \"riskplan-records,1\"; print \"flight,occupancy,neighbourhood,unknown,altitude_in_meters,crashed\"; for(i=0;i<7995;i++) print i \",0,0,1,4.5,0\"; for(i=0;i<5;i++) print 9000+i \",0,0,1,4.5,1\"}' > '${_dir}/blind.csv' && $<TARGET_FILE:riskplan> calibrate --logs '${_dir}/blind.csv' --out '${_dir}/planner.yaml' --bands 0,3,7 --no-plot --model planner > '${_dir}/planner.out' && grep -q 'prior_scale.1. *estimated' '${_dir}/planner.out' && grep -q 'without the prior' '${_dir}/planner.out' && grep -q 'probability: .1, 0.20000000000000001, 0.1333, 0.2' '${_dir}/planner.yaml' && $<TARGET_FILE:riskplan> fly --world two-houses --strategy prior --goals 1 --seed 1 --camera-width 32 --camera-height 24 --no-plots --no-progress --risk-params '${_dir}/planner.yaml' --out '${_dir}/fly_planner' > /dev/null && grep -q 'risk_params .*planner.yaml' '${_dir}/fly_planner/summary.txt' && grep -q 'p_n 1, explore penalty 0.005, clearance, prior .1 0.2 0.1333 0.212' '${_dir}/fly_planner/summary.txt'")
  set_tests_properties(calibrate.SingleCrashRowExitsOneAndWritesNothing
    calibrate.PlannerFitIsFlownAsWritten PROPERTIES LABELS calibration)
  set_tests_properties(calibrate.WritesSyntheticRecords calibrate.FitsAndWritesYaml
    calibrate.NoCrashesExitsOneAndWritesNothing calibrate.UnknownVersionExitsTwo
    calibrate.EmptyFileExitsTwo calibrate.LogisticCannotBeWritten calibrate.FlyUsesRiskParams
    calibrate.FlyBadRiskParamsExitsTwo calibrate.FlyRiskParamsNeedARiskStrategy
    PROPERTIES LABELS calibration)
  unset(_dir)
  unset(_data)
endif()
