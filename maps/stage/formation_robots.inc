# Robot models for the Stage worlds of maps/: our own, with the harness's numbers, so a
# world here simulates what the harness simulates.

# A SICK LMS200: 180 degrees, 181 beams (1 degree), 8 m, mounted 0.16 m ahead of the
# robot's centre (the harness's laser.forward_m).
define formation_sick ranger
(
  sensor(
    range [ 0.0 8.0 ]
    fov 180
    samples 181
  )
  color "blue"
  size [ 0.156 0.155 0.19 ]
)

# A Pioneer 3-AT as the harness has it: a 0.51 m x 0.50 m box footprint, differential
# drive, the stack's default limits (0.7 m/s forward, 0.3 m/s back, 86 deg/s; 0.5 m/s^2,
# 115 deg/s^2), and true poses ("gps" localisation) for the formation driver's input.
define formation_p3at position
(
  size [ 0.51 0.50 0.28 ]
  drive "diff"
  gui_nose 1
  obstacle_return 1
  ranger_return 1
  localization "gps"
  localization_origin [ 0 0 0 0 ]
  velocity_bounds [ -0.3 0.7 0 0 0 0 -86 86 ]
  acceleration_bounds [ -0.5 0.5 0 0 0 0 -115 115 ]
  formation_sick( pose [ 0.16 0 0 0 ] )
)

# A map image as walls 0.8 m high.
define formation_floorplan model
(
  color "gray30"
  boundary 0
  gui_nose 0
  gui_grid 0
  gui_move 0
  gui_outline 0
  gripper_return 0
  fiducial_return 0
  ranger_return 1
  obstacle_return 1
)
