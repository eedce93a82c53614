# A world with an unknown shape on line 5 (for the CLI error tests).
bounds: {min: [0, 0, 0], max: [10, 10, 5]}
obstacles:
  - {shape: box, center: [5, 5, 1], size: [1, 1, 2]}
  - {shape: sphere, center: [2, 2, 1]}
