# riskplan risk-model parameters fitted by maximum likelihood (calibration/README.md).
# Read by calibration::LoadRiskParams; the planner uses neighbour_risk, risk_scale, obstacle_clearance and height_prior,
# everything under fit: is metadata.
neighbour_risk: 0.20386174745944699
risk_scale: 0.027807700971691409
obstacle_clearance: true
height_prior:
  min_altitude_in_meters: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  probability: [0.99992399321124026, 0.19998479864224805, 0.13328986829505832, 0.099061641545505633, 0.082518347407406184, 0.049530820772752816, 0.042349089770475135, 0.032082643765511468, 0.021302875460299613, 0.016041321882755734, 0.0012833057506204586]
fit:
  format: 1
  model: planner
  status: converged
  log_likelihood: -52.557656311537428
  aic: 115.11531262307486
  log_prior: -5.1828100738452152
  fitted_parameters: 5
  rows: 263
  traversals: 27777
  crashes: 9
  unexplainable_crashes: 0
  confidence_level: 0.95
  parameters:
    - name: "risk_scale"
      status: estimated
      estimate: 0.027807700971691409
      standard_error: 0.013438806859935771
      lower_95: 0.0014681235310274841
      upper_95: 0.054147278412355337
      interval: "wald-pearson"
    - name: "neighbour_risk"
      status: estimated
      estimate: 0.0056689265129187729
      standard_error: 0.0019404597692280721
      lower_95: 0.0018656952517828469
      upper_95: 0.009472157774054699
      interval: "wald-pearson"
    - name: "prior_scale[0]"
      status: estimated
      estimate: 0.027805587397637759
      standard_error: 0.019335155524280716
      lower_95: 0.0068380798006158388
      upper_95: 0.10561156236409597
      interval: "profile-likelihood"
      note: "Wald interval reached the bound; profile interval instead (SE kept)"
    - name: "prior_scale[1]"
      status: estimated
      estimate: 0.027546765058623031
      standard_error: 0.019022807926331944
      lower_95: 0.006815601638142996
      upper_95: 0.10302849363050742
      interval: "profile-likelihood"
      note: "Wald interval reached the bound; profile interval instead (SE kept)"
    - name: "prior_scale[2]"
      status: estimated
      estimate: 0.0356857825685057
      standard_error: 0.024804935436544665
      lower_95: 0.0087787489855189593
      upper_95: 0.13543353322230256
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
  solver: "Ceres Solver Report: Iterations: 26, Initial cost: 1.859450e+02, Final cost: 4.025953e+01, Termination: CONVERGENCE"
  provenance:
    command_line: "riskplan experiment calibration (summary of calibration-misset-train)"
    git_revision: "92bbe378b66b-dirty"
    created_utc: ""
    inputs: ["calibration-misset-train/traversals.csv"]
