# riskplan::calibration: maximum-likelihood fit of the risk model's p_n and height prior to logged
# traversals and crashes (calibration/README.md). Ceres is an implementation detail (PRIVATE): no
# public header includes a Ceres header.
add_library(riskplan_calibration
  flight_log_records.cc
  height_prior_stats.cc
  internal/logistic_fit.cc
  internal/risk_hazard.cc
  internal/risk_intervals.cc
  internal/risk_likelihood.cc
  record_csv.cc
  records.cc
  risk_fit.cc
  risk_fit_report.cc
  risk_params_io.cc
  synthetic.cc
)
add_library(riskplan::calibration ALIAS riskplan_calibration)
set_target_properties(riskplan_calibration PROPERTIES
  EXPORT_NAME calibration OUTPUT_NAME riskplan_calibration)
riskplan_module_includes(riskplan_calibration calibration)

# cmake/RiskplanDependencies.cmake finds Ceres (and yaml-cpp) as soon as calibration/ exists; the
# find_package calls here only matter if this folder is configured on its own.
if(NOT TARGET Ceres::ceres)
  find_package(Ceres REQUIRED)
endif()
if(NOT TARGET yaml-cpp)
  find_package(yaml-cpp REQUIRED)
endif()
target_link_libraries(riskplan_calibration
  PUBLIC riskplan::planners
  PRIVATE Ceres::ceres yaml-cpp)
# Flight logs (flightlog/flight_log.h) become records in flight_log_records.cc; the format's
# reader needs no simulator, so calibration links no physics engine.
target_link_libraries(riskplan_calibration PRIVATE riskplan::flightlog)
target_compile_definitions(riskplan_calibration PUBLIC RISKPLAN_CALIBRATION_HAVE_SIM=1)
