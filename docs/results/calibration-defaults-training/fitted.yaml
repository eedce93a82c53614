# riskplan risk-model parameters fitted by maximum likelihood (calibration/README.md).
# Read by calibration::LoadRiskParams; the planner uses neighbour_risk, risk_scale, obstacle_clearance and height_prior,
# everything under fit: is metadata.
neighbour_risk: 0.21031964561861688
risk_scale: 0.040342637800318326
obstacle_clearance: true
height_prior:
  min_altitude_in_meters: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  probability: [0.99991988659717057, 0.19998397731943413, 0.13328932088340284, 0.11923714417367959, 0.099324541096675101, 0.059618572086839794, 0.04208601837156329, 0.031883347251184309, 0.021170542574786379, 0.015941673625592154, 0.0012753338900473724]
fit:
  format: 1
  model: planner
  status: converged
  log_likelihood: -59.627590887945921
  aic: 129.25518177589186
  log_prior: -5.0419656233151295
  fitted_parameters: 5
  rows: 12884
  traversals: 42625
  crashes: 9
  unexplainable_crashes: 0
  confidence_level: 0.95
  parameters:
    - name: "risk_scale"
      status: estimated
      estimate: 0.040342637800318326
      standard_error: 0.017929789101934997
      lower_95: 0.0052008969101269703
      upper_95: 0.075484378690509682
      interval: "wald-pearson"
    - name: "neighbour_risk"
      status: estimated
      estimate: 0.0084848492854831675
      standard_error: 0.0029952481119549824
      lower_95: 0.0026142708612898061
      upper_95: 0.01435542770967653
      interval: "wald-pearson"
    - name: "prior_scale[0]"
      status: estimated
      estimate: 0.040339405814325026
      standard_error: 0.026985610242086178
      lower_95: 0.010390395368379223
      upper_95: 0.14624960882992979
      interval: "profile-likelihood"
      note: "Wald interval reached the bound; profile interval instead (SE kept)"
    - name: "prior_scale[1]"
      status: estimated
      estimate: 0.048103409197430919
      standard_error: 0.031931038740337224
      lower_95: 0.011975426277318846
      upper_95: 0.17544528563897654
      interval: "profile-likelihood"
      note: "Wald interval reached the bound; profile interval instead (SE kept)"
    - name: "prior_scale[2]"
      status: estimated
      estimate: 0.051450333200652142
      standard_error: 0.034286994925149375
      lower_95: 0.013308261201980498
      upper_95: 0.18464783204912555
      interval: "profile-likelihood"
      note: "Wald interval reached the bound; profile interval instead (SE kept)"
  options:
    band_min_altitude_in_meters: [0, 3, 6]
    max_hazard: 20
    prior_log_sd: 0.5
    min_crashes: 5
    planner_neighbour_risk: 1
    planner_explore_penalty: 0.0050000000000000001
    planner_height_prior: [1, 0.20000000000000001, 0.1333, 0.10000000000000001, 0.083299999999999999, 0.050000000000000003, 0.033000000000000002, 0.025000000000000001, 0.0166, 0.012500000000000001, 0.001]
    max_occupancy_scale: 100
    max_num_iterations: 200
    function_tolerance: 9.9999999999999998e-13
    gradient_tolerance: 1e-14
    parameter_tolerance: 9.9999999999999998e-13
    at_bound_tolerance: 9.9999999999999995e-08
  solver: "Ceres Solver Report: Iterations: 32, Initial cost: 1.311180e+02, Final cost: 5.426991e+01, Termination: CONVERGENCE"
  provenance:
    command_line: "riskplan experiment calibration (summary of calibration-defaults-train)"
    git_revision: "338b418e97a4"
    created_utc: ""
    inputs: ["calibration-defaults-train/traversals.csv"]
