# fitted parameters for the fly --risk-params test
neighbour_risk: 0.05
height_prior:
  min_altitude_in_meters: [0, 3, 6]
  probability: [0.3, 0.1, 0.01]
