# The fuzz targets, NAME=MODULE: fuzz/NAME_fuzzer.cc reads one input format with the loader of
# riskplan::MODULE, and fuzz/corpus/NAME/ is its checked-in corpus. Included by fuzz/CMakeLists.txt
# (the libFuzzer programs) and tests/fuzz/tests.cmake (the corpus replay tests).
set(riskplan_fuzzers
  movingai_map=core
  movingai_scen=core
  voxmap=core
  world_yaml=maps
  flight_log=flightlog
  record_csv=calibration
  risk_params=calibration
  experiment_csv=experiments)
