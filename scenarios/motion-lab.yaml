# Motion lab: the open flight volume of the localization and motion-primitive experiments
# (Xiao et al., SSRR 2018, [Xiao2018loc: reported results]; Xiao et al., SSRR 2019, [Xiao2019prim: motion primitives]).
#
# What it models: an obstacle-free motion-capture lab with the Fotokite ground station (the
# reel) in the middle of the floor. The SSRR 2019 volume is 4 x 4 x 2.5 m; the SSRR 2018
# localization targets reach 3 m from the reel along the -45 degree azimuth (2.12 m along x and
# y), so the map spans 6.4 x 6.4 m to hold both sets of experiments with the walls clear of them. Nothing but the floor is an
# obstacle; the map's bounds are the lab's walls.
#
# The reel stands 1.15 m above the floor (a stand or the UGV's mast, not modelled as an
# obstacle). The simulated tether sags 0.9-1.3 m below the straight model's estimate at the
# lowest, farthest localization targets (docs/validation.md); with the reel on the floor the
# straight-model flights to those targets would end in the floor.
#
# Source of each figure: the flight volumes and paths are published ([Xiao2018loc: reported results], [Xiao2019prim: motion primitives]); the reel's
# height (1.15 m) and the map's extent beyond the SSRR 2019 volume are ESTIMATES.
#
# Frame: x, y horizontal, z up, origin on the floor under the reel; metres. The papers' Fotokite frame
# (x, y up, z) maps to ours as (x, y, z)_ours = (z, x, y)_Fotokite (docs/frames.md).
name: motion-lab

map:
  bounds: {min: [-3.2, -3.2, -0.05], max: [3.2, 3.2, 4.5]}
  resolution: 0.05
  visibility: {rays: 64, max_range: 8.0}
  objects:
    - {name: floor, ground: {height: 0.0}, colour: "#8c8c8c"}

ugv:
  position: [0.0, 0.0, 0.0]
  yaw_deg: 0
  reel_offset: [0.0, 0.0, 1.15]

uav:
  # Flight tolerance: the airframe (body_radius, what collides in the simulator) plus 0.3 m for
  # the hover to stray, the Fotokite's hover stability being 0.2 to 0.4 m [Xiao2018loc: reported
  # results] (docs/architecture.md, departure 17).
  radius: 0.5
  body_radius: 0.2
  max_tether_length: 10.0

tasks:
  # A marker on the floor ahead of the reel, for the camera to look at.
  - {name: floor-marker, affordance: reachability, point: [2.0, 0.0, 0.05], heading_deg: 180}

viewpoint_study:
  viewpoints: ../data/viewpoint-study/viewpoints.csv
  trials: ../data/viewpoint-study/trials.csv
