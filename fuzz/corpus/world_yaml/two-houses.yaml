# The world of the thesis's visual comparison (ch. 6.3, fig. 6.4): two houses in a row along a
# street. A flight along the row (y = 12) either keeps its altitude over both houses or drops
# into the street (y 18-24) between them.
# Metres, x east, y north, z up; `center` is the middle of a solid.
name: two-houses
bounds: {min: [0, 0, 0], max: [60, 30, 15]}
ground: {height: 0}
obstacles:
  - {shape: box, label: house, center: [20, 12, 3], size: [10, 8, 6]}
  - {shape: box, label: roof, center: [20, 12, 7], size: [10, 4, 2]}
  - {shape: box, label: house, center: [40, 12, 3], size: [10, 8, 6]}
  - {shape: box, label: roof, center: [40, 12, 7], size: [10, 4, 2]}
surfaces:
  - {label: street, center: [30, 21], size: [60, 6]}
