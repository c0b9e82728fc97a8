# Five robots: the leader in front and two ranks of two behind it, as wide as the triangle
# (1.8 m between the followers' centres), for the five-robot variants of the paper's
# experiments. Every key not written here takes its default (the values triangle.yaml
# shows). Format: plugin/config/README.md.
formation:
  robots: [leader, left, right, rear_left, rear_right]
  leader: leader
  # Offsets in the leader's frame (x forward, y left) [m].
  shape:
    leader: [0.0, 0.0]
    left: [-1.2, 0.9]
    right: [-1.2, -0.9]
    rear_left: [-2.4, 0.9]
    rear_right: [-2.4, -0.9]
  angle_reference: leader_heading
  links:
    - {robots: [leader, left], kind: both}
    - {robots: [leader, right], kind: both}
    - {robots: [left, right], kind: linear}
    - {robots: [left, rear_left], kind: both}
    - {robots: [right, rear_right], kind: both}
    - {robots: [rear_left, rear_right], kind: linear}
