# The calibrated parameters the held-out missions of this loop flew (after its rounds; rounds.csv).
# Fly more held-out missions with them: riskplan experiment calibration --phase evaluate --fitted-params calibrated.yaml
neighbour_risk: 0.37066578659898675
risk_scale: 0.06832312529824258
height_prior:
  min_altitude_in_meters: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  probability: [0.9999784032285799, 0.199995680645716, 0.1332971211503697, 0.09963653305583631, 0.08299723203551164, 0.049818266527918154, 0.054323494239325525, 0.04115416230251934, 0.02732636376887284, 0.02057708115125967, 0.0016461664921007734]
