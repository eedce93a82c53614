# riskplan::flightlog — the flight-log format ("riskplan-flight-log"): the simulator writes it,
# calibration reads it. Depends on the C++ standard library only, so reading logs needs no physics
# engine.
add_library(riskplan_flightlog flight_log.cc)
add_library(riskplan::flightlog ALIAS riskplan_flightlog)
set_target_properties(riskplan_flightlog PROPERTIES
  EXPORT_NAME flightlog OUTPUT_NAME riskplan_flightlog)
riskplan_module_includes(riskplan_flightlog flightlog)
