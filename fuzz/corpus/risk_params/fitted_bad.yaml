neighbour_risk: 0.05
height_prior:
  min_altitude_in_meters: [0, 3]
  probability: [0.3]
