# The default world, after thesis ch. 6.1 (fig. 6.1): 80 m x 80 m.
# - Three office buildings of the same size, 20 m x 12 m x 10 m: one long facade is
#   20 m x 10 m = 200 m^2. office-1 and office-2 stand 4 m apart, so a path from the west to the
#   east chooses between the short risky gap and a longer safe detour (or climbing over 10 m).
# - A street along x (y 16-24) lined with houses (6 m walls and a 2 m roof ridge), trees
#   (trunk + crown cylinders) and lamp posts, so flying low is harder than flying high.
# Metres, x east, y north, z up; `center` is the middle of a solid; yaw in degrees about +z.
name: default
bounds: {min: [0, 0, 0], max: [80, 80, 25]}
ground: {height: 0}
obstacles:
  - {shape: box, label: office, center: [20, 60, 5], size: [20, 12, 10]}
  - {shape: box, label: office, center: [20, 44, 5], size: [20, 12, 10]}
  - {shape: box, label: office, center: [62, 62, 5], size: [20, 12, 10], yaw_degrees: 30}

  # Houses north of the street (y 26-34) ...
  - {shape: box, label: house, center: [8, 30, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [8, 30, 7], size: [8, 4, 2]}
  - {shape: box, label: house, center: [22, 30, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [22, 30, 7], size: [8, 4, 2]}
  - {shape: box, label: house, center: [36, 30, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [36, 30, 7], size: [8, 4, 2]}
  - {shape: box, label: house, center: [50, 30, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [50, 30, 7], size: [8, 4, 2]}
  - {shape: box, label: house, center: [64, 30, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [64, 30, 7], size: [8, 4, 2]}
  # ... and south of it (y 4-12).
  - {shape: box, label: house, center: [15, 8, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [15, 8, 7], size: [4, 8, 2]}
  - {shape: box, label: house, center: [29, 8, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [29, 8, 7], size: [4, 8, 2]}
  - {shape: box, label: house, center: [43, 8, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [43, 8, 7], size: [4, 8, 2]}
  - {shape: box, label: house, center: [57, 8, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [57, 8, 7], size: [4, 8, 2]}
  - {shape: box, label: house, center: [71, 8, 3], size: [8, 8, 6]}
  - {shape: box, label: roof, center: [71, 8, 7], size: [4, 8, 2]}

  # Street trees between the northern houses: trunk 3 m, crown from 3 m to 7 m.
  - {shape: cylinder, label: trunk, center: [15, 27, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [15, 27, 5], radius: 2, height: 4}
  - {shape: cylinder, label: trunk, center: [29, 27, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [29, 27, 5], radius: 2, height: 4}
  - {shape: cylinder, label: trunk, center: [43, 27, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [43, 27, 5], radius: 2, height: 4}
  - {shape: cylinder, label: trunk, center: [57, 27, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [57, 27, 5], radius: 2, height: 4}
  - {shape: cylinder, label: trunk, center: [72, 27, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [72, 27, 5], radius: 2, height: 4}
  # Lamp posts on the south kerb: thin obstacles, 0.3 m across.
  - {shape: cylinder, label: lamp, center: [10, 15, 3], radius: 0.15, height: 6}
  - {shape: cylinder, label: lamp, center: [30, 15, 3], radius: 0.15, height: 6}
  - {shape: cylinder, label: lamp, center: [50, 15, 3], radius: 0.15, height: 6}
  - {shape: cylinder, label: lamp, center: [70, 15, 3], radius: 0.15, height: 6}
  # A park east of the offices and scattered trees.
  - {shape: cylinder, label: trunk, center: [40, 44, 1.5], radius: 0.3, height: 3}
  - {shape: cylinder, label: crown, center: [40, 44, 5.5], radius: 2.5, height: 5}
  - {shape: cylinder, label: trunk, center: [46, 40, 1.5], radius: 0.3, height: 3}
  - {shape: cylinder, label: crown, center: [46, 40, 5.5], radius: 2.5, height: 5}
  - {shape: cylinder, label: trunk, center: [44, 50, 1.5], radius: 0.3, height: 3}
  - {shape: cylinder, label: crown, center: [44, 50, 5.5], radius: 2.5, height: 5}
  - {shape: cylinder, label: trunk, center: [38, 56, 1.5], radius: 0.3, height: 3}
  - {shape: cylinder, label: crown, center: [38, 56, 5.5], radius: 2.5, height: 5}
  - {shape: cylinder, label: trunk, center: [47, 59, 1.5], radius: 0.3, height: 3}
  - {shape: cylinder, label: crown, center: [47, 59, 5], radius: 2, height: 4}
  - {shape: cylinder, label: trunk, center: [5, 45, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [5, 45, 5], radius: 2, height: 4}
  - {shape: cylinder, label: trunk, center: [5, 70, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [5, 70, 5], radius: 2, height: 4}
  - {shape: cylinder, label: trunk, center: [35, 74, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [35, 74, 5], radius: 2, height: 4}
  - {shape: cylinder, label: trunk, center: [76, 44, 1.5], radius: 0.25, height: 3}
  - {shape: cylinder, label: crown, center: [76, 44, 5], radius: 2, height: 4}
surfaces:
  - {label: street, center: [40, 20], size: [80, 8]}
