# Indoor mock-up: the paper's indoor test ([Xiao2020tava], "Field
# Deployment" > "Indoor Test").
#
# What it models: a room after an earthquake, cluttered with office supplies. Two column-shaped
# cardboard obstacles, one blue and one white, stand with a narrow gap between them; a sensor
# lies hidden on the floor behind them. Clutter closes every other way to the sensor, so the
# UGV's arm must pass through the gap (task pass-gap, passability) and then grasp the sensor
# (task grasp-sensor, manipulability). The columns are cardboard, so the tether may touch them
# (the paper plans two contacts on the blue one); nothing else may be touched. Nothing stands
# behind the team (the paper flies a straight path to a viewpoint behind and above it), and the
# clutter left of the blue column is low, so the UAV can fly around that column to a side view
# of the sensor.
#
# Source of each figure: the paper gives no dimensions. Everything here is an ESTIMATE chosen to
# match its description: the room (8 x 6 x 3 m), the columns (0.4 x 0.4 x 2.0 m), the gap
# (0.6 m, wide enough for a PackBot arm), the sensor (a 12 cm puck) and all the clutter. The
# gap, columns and sensor pocket are placed on 0.1 m voxel faces so the gap stays exactly six
# voxels wide.
#
# Frame: x forward (the direction the UGV faces at the start), y left, z up; metres.
name: indoor-mockup

map:
  bounds: {min: [0.0, 0.0, -0.1], max: [8.0, 6.0, 3.0]}
  resolution: 0.1
  visibility: {rays: 64, max_range: 10.0}
  objects:
    - {name: floor, ground: {height: 0.0}, colour: "#8c8c8c"}
    # Low partition walls on the right and far sides; the left side and the entry side (x = 0,
    # behind the team) are open.
    - name: partition-right
      box: {center: [4.0, 0.05, 0.6], size: [8.0, 0.1, 1.2]}
      colour: "#c8c0b0"
    - name: partition-far
      box: {center: [7.95, 3.0, 0.6], size: [0.1, 6.0, 1.2]}
      colour: "#c8c0b0"

    # The two cardboard columns. Gap between them: y in [2.7, 3.3].
    - name: white-column
      box: {center: [4.2, 2.5, 1.0], size: [0.4, 0.4, 2.0], yaw_deg: 0}
      colour: "#f0f0f0"
      tether_contact: true
    - name: blue-column
      box: {center: [4.2, 3.5, 1.0], size: [0.4, 0.4, 2.0], yaw_deg: 0}
      colour: "#1f5fd0"
      tether_contact: true

    # The clutter that walls in the sensor's pocket (x in [4.4, 5.6], y in [2.3, 3.7]) on the
    # three sides the gap does not face. Each piece touches its neighbours and the columns, so
    # the gap is the only way in at ground level. Everything is below 0.9 m.
    - name: overturned-desk
      box: {center: [4.8, 2.05, 0.4], size: [1.6, 0.5, 0.8]}
      colour: "#8b5a2b"
    - name: archive-box-1
      box: {center: [4.4, 4.0, 0.3], size: [0.8, 0.6, 0.6]}
      colour: "#b8946a"
    - name: archive-box-2
      box: {center: [5.2, 4.0, 0.25], size: [0.8, 0.6, 0.5]}
      colour: "#b8946a"
    - name: toppled-filing-cabinet
      box: {center: [5.85, 3.05, 0.35], size: [0.5, 2.5, 0.7]}
      colour: "#7a7f85"

    # The hidden sensor.
    - name: sensor
      cylinder: {base: [5.0, 3.0, 0.0], radius: 0.06, height: 0.12}
      colour: "#ff8c00"

    # Office clutter elsewhere in the room, none of it behind the team (x < 3, 1.8 < y < 4.2).
    - name: office-chair-1
      box: {center: [2.2, 1.0, 0.45], size: [0.5, 0.5, 0.9], yaw_deg: 20}
      colour: "#303030"
    - name: office-chair-2
      box: {center: [6.9, 3.0, 0.45], size: [0.5, 0.5, 0.9], yaw_deg: 35}
      colour: "#303030"
    - name: printer-carton
      box: {center: [6.6, 1.2, 0.25], size: [0.6, 0.5, 0.5], yaw_deg: 10}
      colour: "#b8946a"
    - name: toppled-bookshelf
      box: {center: [3.6, 5.2, 0.2], size: [1.8, 0.4, 0.4], yaw_deg: -15}
      colour: "#8b5a2b"
    - name: waste-bin-1
      cylinder: {base: [3.4, 1.3, 0.0], radius: 0.18, height: 0.45}
      colour: "#4a4a4a"
    - name: waste-bin-2
      cylinder: {base: [6.8, 4.8, 0.0], radius: 0.15, height: 0.4}
      colour: "#4a4a4a"
    - name: exercise-ball
      sphere: {center: [2.0, 5.0, 0.3], radius: 0.3}
      colour: "#3a9a3a"
    - name: binder-1
      box: {center: [3.8, 1.9, 0.04], size: [0.3, 0.25, 0.08], yaw_deg: 40}
      colour: "#d03030"
    - name: binder-2
      box: {center: [5.2, 4.9, 0.04], size: [0.3, 0.25, 0.08], yaw_deg: -25}
      colour: "#3050d0"
    - name: paper-stack
      box: {center: [6.3, 2.4, 0.05], size: [0.3, 0.2, 0.1]}
      colour: "#f5f5f0"
    - name: mug
      cylinder: {base: [3.3, 4.3, 0.0], radius: 0.05, height: 0.1}
      colour: "#e0e0e0"

# The PackBot stops in front of the gap, facing it; the UAV perches on its landing platform.
ugv:
  position: [3.0, 3.0, 0.0]
  yaw_deg: 0
  reel_offset: [-0.2, 0.0, 0.45]

uav:
  # Flight tolerance: the airframe (body_radius, what collides in the simulator) plus 0.3 m for
  # the hover to stray, the Fotokite's hover stability being 0.2 to 0.4 m [Xiao2018loc: reported
  # results] (docs/architecture.md, departure 17).
  radius: 0.5
  body_radius: 0.2
  max_tether_length: 10.0

tasks:
  # The arm passes through the gap, heading forward (+x).
  - {name: pass-gap, affordance: passability, point: [4.2, 3.0, 0.4], heading_deg: 0}
  # The gripper takes the sensor, just above it, reaching forward (+x) from the gap.
  - {name: grasp-sensor, affordance: manipulability, point: [5.0, 3.0, 0.25], heading_deg: 0}

# The viewpoint study that values views of the tasks (data/viewpoint-study/README.md).
viewpoint_study:
  viewpoints: ../data/viewpoint-study/viewpoints.csv
  trials: ../data/viewpoint-study/trials.csv

# Risk: the paper profile (config/risk-paper.yaml), the magnitudes of the paper's worked
# examples, because this scenario reproduces the paper's indoor test and docs/validation.md
# compares its plans with the paper's. The default field profile reads the same flights far
# smaller (docs/architecture.md, "Risk profiles").
risk: {profile: paper}
