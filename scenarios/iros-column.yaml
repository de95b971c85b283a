# IROS column: the flight volume of the tether contact-planning experiments (Xiao et al.,
# IROS 2018; [Xiao2018plan: reported results], planners in [Xiao2018plan: the ray-casting planner] and [Xiao2018plan: contact-point planning]).
#
# What it models: the motion-capture volume, 3.3 x 3.3 x 2.97 m, with one square cardboard
# shaft of 0.33 x 0.33 m in its centre. Cardboard was chosen so that tether contact is safe,
# so the tether may wrap the shaft's vertical edges. The Fotokite ground station (the reel)
# stands on the floor near one side of the volume. With a straight tether, ray casting reaches
# 60 % of the free space; with contact planning, 100 %. The task lies behind the column, out of
# the reel's line of sight, so reaching it needs one or two contacts.
#
# The shaft's height: the digest prints the shaft as 0.33 x 0.33 x 0.297 m, but the published
# waypoint files put contact points on the shaft's vertical edges at heights of 3.18 to 4.08
# planner units (x 0.33 m = 1.05 to 1.35 m), so the shaft is far taller than 0.297 m. We read
# 0.297 as a slip for 2.97 m: the shaft spans the volume from floor to top, as a tether-wrapping
# shaft in those experiments must.
#
# Source of each figure: the volume and the shaft's cross-section are published; the shaft's
# height is inferred as above. The ground station's position (0.33 m from the -x side, centred
# in y) and the reel's height (0.15 m) are ESTIMATES. Resolution 0.055 m puts 6 voxels across the
# shaft and every face of it on a voxel face.
#
# Frame: x from the reel's side across the volume, y left, z up; metres.
name: iros-column

map:
  bounds: {min: [0.0, 0.0, -0.055], max: [3.3, 3.3, 2.97]}
  resolution: 0.055
  visibility: {rays: 64, max_range: 5.0}
  objects:
    - {name: floor, ground: {height: 0.0}, colour: "#8c8c8c"}
    - name: cardboard-shaft
      box: {center: [1.65, 1.65, 1.485], size: [0.33, 0.33, 2.97]}
      colour: "#b8946a"
      tether_contact: true

# The ground station on the floor; there is no UGV in these experiments.
ugv:
  position: [0.33, 1.65, 0.0]
  yaw_deg: 0
  reel_offset: [0.0, 0.0, 0.15]

uav:
  # Flight tolerance: the airframe (body_radius, what collides in the simulator) plus 0.3 m for
  # the hover to stray, the Fotokite's hover stability being 0.2 to 0.4 m [Xiao2018loc: reported
  # results] (docs/architecture.md, departure 17).
  radius: 0.5
  body_radius: 0.2
  # On this 0.055 m grid every wrap is approached through states nearer its edge than 0.1 m:
  # the second try keeps no wrap margin, or the shaft could not be wrapped at all.
  approach_wrap_margin: 0.0
  max_tether_length: 10.0

tasks:
  # Directly behind the shaft as seen from the reel.
  - {name: behind-column, affordance: reachability, point: [2.8, 1.65, 1.0], heading_deg: 0}

# The viewpoint study that values views of the tasks (data/viewpoint-study/README.md).
viewpoint_study:
  viewpoints: ../data/viewpoint-study/viewpoints.csv
  trials: ../data/viewpoint-study/trials.csv
