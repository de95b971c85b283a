# Staircase: the Fukushima staircase mock-up of the dissertation's integrated demo
# ([Xiao2020tava: the staircase demonstration]; the seed paper's team figure shows the same scene: "picking up a
# sensor and dropping it into a radiation pipe in a confined staircase").
#
# What it models: a confined stairwell. A flight of stairs with a railing climbs to a landing;
# the landing's edge has a railing with a gap in it, and below that gap, on the ground floor,
# is the "contamination pool" (a low-walled tank). The PackBot stands on the landing and drops
# a sensor between the railings into the pool. The dissertation's two hand-assigned viewpoints
# were "left, between railings" (reward 1.0) and "open centre" (0.9); both lie in the open
# volume above the pool. Tasks are at the drop point.
#
# Resolution: 0.4 m, the voxel size of the dissertation's map (pre-mapped by LiDAR, then
# refined by hand), so that later risk figures can be compared with its per-state tables.
# Railings and pool walls are thinner than a voxel and fill one 0.4 m layer each.
#
# Source of each figure: only the voxel size (0.4 m) is published. The stairwell (8 x 6 x
# 5.2 m), the 45-degree flight (six 0.4 m steps), the landing at 2.4 m, railing heights (1 m),
# the 0.8 m railing gap and the pool are ESTIMATES from the descriptions.
#
# Frame: x along the flight (uphill), y left, z up; metres.
name: staircase

map:
  bounds: {min: [0.0, 0.0, -0.4], max: [8.0, 6.0, 5.2]}
  resolution: 0.4
  objects:
    - {name: floor, ground: {height: 0.0}, colour: "#8c8c8c"}
    - name: wall-right
      box: {center: [4.0, 0.1, 2.6], size: [8.0, 0.2, 5.2]}
      colour: "#b0aca4"
    - name: wall-left
      box: {center: [4.0, 5.9, 2.6], size: [8.0, 0.2, 5.2]}
      colour: "#b0aca4"
    - name: wall-back
      box: {center: [7.9, 3.0, 2.6], size: [0.2, 6.0, 5.2]}
      colour: "#b0aca4"

    # The landing (the upper floor): x in [4.8, 7.6], top at 2.4 m; a ceiling 2.4 m above it.
    - name: landing
      box: {center: [6.2, 3.0, 1.2], size: [2.8, 5.6, 2.4]}
      colour: "#9a9a94"
    - name: ceiling-over-landing
      box: {center: [6.2, 3.0, 5.0], size: [2.8, 5.6, 0.4]}
      colour: "#9a9a94"

    # The flight: six steps of 0.4 m run and rise from x = 2.4 up to the landing, y in [0.2, 2].
    - {name: step-1, box: {center: [2.6, 1.1, 0.2], size: [0.4, 1.8, 0.4]}, colour: "#9a9a94"}
    - {name: step-2, box: {center: [3.0, 1.1, 0.4], size: [0.4, 1.8, 0.8]}, colour: "#9a9a94"}
    - {name: step-3, box: {center: [3.4, 1.1, 0.6], size: [0.4, 1.8, 1.2]}, colour: "#9a9a94"}
    - {name: step-4, box: {center: [3.8, 1.1, 0.8], size: [0.4, 1.8, 1.6]}, colour: "#9a9a94"}
    - {name: step-5, box: {center: [4.2, 1.1, 1.0], size: [0.4, 1.8, 2.0]}, colour: "#9a9a94"}
    - {name: step-6, box: {center: [4.6, 1.1, 1.2], size: [0.4, 1.8, 2.4]}, colour: "#9a9a94"}

    # The stair railing on the flight's open side (y = 2.0), 1 m above the steps, as three
    # panels that each span two steps.
    - name: stair-railing-1
      box: {center: [2.8, 2.025, 1.0], size: [0.8, 0.05, 1.6]}
      colour: "#d8c040"
    - name: stair-railing-2
      box: {center: [3.6, 2.025, 1.8], size: [0.8, 0.05, 1.6]}
      colour: "#d8c040"
    - name: stair-railing-3
      box: {center: [4.4, 2.025, 2.6], size: [0.8, 0.05, 1.6]}
      colour: "#d8c040"

    # The landing railing along its edge (x = 4.8), with the drop gap at y in [3.2, 4.0].
    - name: landing-railing-right
      box: {center: [4.825, 2.6, 2.9], size: [0.05, 1.2, 1.0]}
      colour: "#d8c040"
    - name: landing-railing-left
      box: {center: [4.825, 4.9, 2.9], size: [0.05, 1.8, 1.0]}
      colour: "#d8c040"

    # The contamination pool below the gap: x in [2.4, 4.8], y in [2.4, 5.6], walls 0.8 m high;
    # the landing's face closes its far side.
    - name: pool-wall-near
      box: {center: [2.45, 4.0, 0.4], size: [0.1, 3.2, 0.8]}
      colour: "#c05050"
    - name: pool-wall-right
      box: {center: [3.6, 2.45, 0.4], size: [2.4, 0.1, 0.8]}
      colour: "#c05050"
    - name: pool-wall-left
      box: {center: [3.6, 5.55, 0.4], size: [2.4, 0.1, 0.8]}
      colour: "#c05050"

# The PackBot on the landing, facing the gap (-x); the Fotokite ground station rides on it.
ugv:
  position: [5.8, 3.6, 2.4]
  yaw_deg: 180
  reel_offset: [-0.2, 0.0, 0.45]

uav:
  # Flight tolerance: the airframe (body_radius, what collides in the simulator) plus 0.3 m for
  # the hover to stray, the Fotokite's hover stability being 0.2 to 0.4 m [Xiao2018loc: reported
  # results] (docs/architecture.md, departure 17).
  radius: 0.5
  body_radius: 0.2
  max_tether_length: 10.0

tasks:
  # The gripper releases the sensor just past the landing's edge, over the pool.
  - {name: drop-sensor, affordance: manipulability, point: [4.6, 3.6, 2.6], heading_deg: 180}
  # The same point seen as a reach: is the gripper over the pool, clear of the railings?
  - {name: reach-drop-point, affordance: reachability, point: [4.6, 3.6, 2.6], heading_deg: 180}

# The viewpoint study that values views of the tasks (data/viewpoint-study/README.md).
viewpoint_study:
  viewpoints: ../data/viewpoint-study/viewpoints.csv
  trials: ../data/viewpoint-study/trials.csv

# Risk: the paper profile (config/risk-paper.yaml): this is the map its per-state magnitudes were
# calibrated on (the staircase tables, 0.4 m voxels), so later risk figures compare with those
# tables and docs/validation.md's reproduction holds. The default field profile reads the same
# flights far smaller (docs/architecture.md, "Risk profiles").
risk: {profile: paper}
