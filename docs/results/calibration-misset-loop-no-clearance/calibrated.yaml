# The calibrated parameters the held-out missions of this loop flew (after its rounds; rounds.csv).
# Fly more held-out missions with them: riskplan experiment calibration --phase evaluate --fitted-params calibrated.yaml
neighbour_risk: 0.2296203523222747
risk_scale: 0.05454631310316275
height_prior:
  min_altitude_in_meters: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  probability: [0.9999373465356018, 0.19998746930712039, 0.13329164829319573, 0.2, 0.1666, 0.1, 0.04236741591006576, 0.03209652720459527, 0.02131209406385126, 0.016048263602297635, 0.0012838610881838108]
