# Disaster City Prop 133: the paper's outdoor test ([Xiao2020tava],
# "Field Deployment" > "Outdoor Test").
#
# What it models: a collapsed multi-storey concrete building with two stranded cars. The team
# enters through a gap in the west facade (the entry point, x = 6, y in [3, 6.5]).
#  - Car 1 was on the 2nd floor and is now squeezed between the collapsed 2nd and 3rd floors:
#    it sits on a fallen slab with the 3rd-floor slab resting on its crushed roof. Only a band
#    of side windows stays open; the UGV's camera cannot reach that height.
#  - Car 2 was tipped onto its side. Its roof now faces the UGV (+y side), and the open sunroof
#    in it is the only way for the arm into the car. The car is several boxes that leave the
#    sunroof as a hole in the roof and the upper side window open (glass is invisible to a map,
#    and the paper's UAV looks down through it).
# Tilted slabs are drawn as steps of flat boxes, some slightly yawed, since primitives only yaw.
# Tether contact is forbidden everywhere (the paper: sharp edges could cut the tether), which
# is the default for every object.
#
# Tasks:
#  - inspect-car-1, reachability: the operator needs to see into car 1 at a height the UGV
#    cannot reach. Of the four studied affordances this is closest to reachability (a robot
#    relating to a target out of its reach); traversability is about the UGV crossing terrain,
#    which it does not do here. The paper flew to a hand-picked viewpoint; here the task point is
#    outside car 1's open window band, looking in (+y).
#  - insert-car-2, manipulability: the arm's insertion depth through the sunroof; the point is
#    just inside the sunroof and the arm moves along -y.
# The paper drove the team from the entry point to car 1, then to car 2. A scenario has one UGV
# pose, so the UGV stands at its car-2 stop, in front of the sunroof, from where car 1's window
# is also within about 5 m of tether.
#
# Source of each figure: the paper gives no dimensions. The site (30 x 20 x 10 m), the building,
# slabs, columns, rubble and both cars are ESTIMATES from the paper's description (cars are
# sedan-sized, about 4.5 x 1.8 x 1.5 m). Car 2's sunroof and car 1's window band lie on the
# 0.25 m voxel faces so they stay open in the map.
#
# Frame: x east (into the building), y north, z up; metres.
name: disaster-city-prop133

map:
  bounds: {min: [0.0, 0.0, -0.25], max: [30.0, 20.0, 10.0]}
  resolution: 0.25
  visibility: {rays: 64, max_range: 15.0}
  objects:
    - {name: ground, ground: {height: 0.0}, colour: "#6b6558"}

    # Exterior walls, partly fallen. The west facade leaves the entry point open.
    - name: south-wall
      box: {center: [17.0, 1.25, 1.5], size: [22.0, 0.5, 3.0]}
      colour: "#9a9a94"
    - name: north-wall
      box: {center: [17.0, 18.75, 3.25], size: [22.0, 0.5, 6.5]}
      colour: "#9a9a94"
    - name: east-wall
      box: {center: [27.75, 10.0, 4.75], size: [0.5, 18.0, 9.5]}
      colour: "#9a9a94"
    - name: facade-south
      box: {center: [6.25, 2.0, 2.0], size: [0.5, 2.0, 4.0]}
      colour: "#9a9a94"
    - name: facade-north
      box: {center: [6.25, 12.75, 3.0], size: [0.5, 12.5, 6.0]}
      colour: "#9a9a94"
    - name: entry-lintel
      box: {center: [6.25, 4.75, 3.6], size: [0.5, 3.5, 0.6]}
      colour: "#9a9a94"

    # Columns on a 6 m x 5 m grid; the shorter ones broke in the collapse.
    - {name: column-10-5, box: {center: [10.0, 5.0, 1.0], size: [0.5, 0.5, 2.0]}, colour: "#a8a8a0"}
    - {name: column-16-5, box: {center: [16.0, 5.0, 1.75], size: [0.5, 0.5, 3.5]}, colour: "#a8a8a0"}
    - {name: column-22-5, box: {center: [22.0, 5.0, 3.25], size: [0.5, 0.5, 6.5]}, colour: "#a8a8a0"}
    - {name: column-10-10, box: {center: [10.0, 10.0, 2.0], size: [0.5, 0.5, 4.0]}, colour: "#a8a8a0"}
    - {name: column-16-10, box: {center: [16.0, 10.0, 4.75], size: [0.5, 0.5, 9.5]}, colour: "#a8a8a0"}
    - {name: column-22-10, box: {center: [22.0, 10.0, 4.75], size: [0.5, 0.5, 9.5]}, colour: "#a8a8a0"}
    - {name: column-10-15, box: {center: [10.0, 15.0, 3.25], size: [0.5, 0.5, 6.5]}, colour: "#a8a8a0"}
    - {name: column-16-15, box: {center: [16.0, 15.0, 4.75], size: [0.5, 0.5, 9.5]}, colour: "#a8a8a0"}
    - {name: column-22-15, box: {center: [22.0, 15.0, 4.75], size: [0.5, 0.5, 9.5]}, colour: "#a8a8a0"}

    # The collapsed 2nd floor (originally at 3.3 m): steps down towards the entry. Car 1 rests
    # on the middle step, whose top is at 1.5 m.
    - name: floor2-step-low
      box: {center: [11.25, 11.5, 0.6], size: [2.5, 9.0, 0.3], yaw_deg: 4}
      colour: "#8f8f88"
    - name: floor2-step-car
      box: {center: [15.25, 11.5, 1.35], size: [5.5, 9.0, 0.3]}
      colour: "#8f8f88"
    - name: floor2-step-high
      box: {center: [19.5, 11.5, 2.1], size: [3.0, 9.0, 0.3], yaw_deg: -3}
      colour: "#8f8f88"
    - name: floor2-intact
      box: {center: [24.25, 11.5, 3.15], size: [6.5, 15.0, 0.3]}
      colour: "#8f8f88"

    # The collapsed 3rd floor (originally at 6.6 m): resting on car 1's roof, then stepping up
    # to the part still held by the rear columns; a piece of the roof slab remains above it.
    - name: floor3-on-car
      box: {center: [15.25, 11.0, 3.125], size: [6.0, 9.0, 0.25]}
      colour: "#8f8f88"
    - name: floor3-step
      box: {center: [20.125, 11.0, 4.35], size: [3.75, 9.0, 0.3], yaw_deg: 3}
      colour: "#8f8f88"
    - name: floor3-intact
      box: {center: [24.75, 11.0, 6.75], size: [5.5, 15.0, 0.3]}
      colour: "#8f8f88"
    - name: roof-remnant
      box: {center: [25.75, 10.0, 9.5], size: [3.5, 18.0, 0.3]}
      colour: "#8f8f88"

    # Car 1, squeezed: lower body on the slab (z 1.5 to 2.25), an open window band (z 2.25 to
    # 2.75) between four pillars, and the crushed roof (z 2.75 to 3.0) under the 3rd floor.
    - name: car1-body
      box: {center: [15.25, 7.9, 1.875], size: [4.4, 1.8, 0.75]}
      colour: "#b03a2e"
    - {name: car1-pillar-fr, box: {center: [14.075, 7.125, 2.5], size: [0.15, 0.15, 0.5]}, colour: "#b03a2e"}
    - {name: car1-pillar-fl, box: {center: [14.075, 8.675, 2.5], size: [0.15, 0.15, 0.5]}, colour: "#b03a2e"}
    - {name: car1-pillar-rr, box: {center: [16.525, 7.125, 2.5], size: [0.15, 0.15, 0.5]}, colour: "#b03a2e"}
    - {name: car1-pillar-rl, box: {center: [16.525, 8.675, 2.5], size: [0.15, 0.15, 0.5]}, colour: "#b03a2e"}
    - name: car1-roof
      box: {center: [15.3, 7.9, 2.875], size: [2.6, 1.8, 0.25]}
      colour: "#b03a2e"

    # Car 2, on its side: x from 17.0 (front) to 21.5 (rear); its floor pan faces -y (y = 2.5),
    # its roof faces +y (y = 4.0); the side it lies on is the ground, the other side is up.
    - name: car2-lower-side
      box: {center: [19.25, 3.25, 0.125], size: [4.5, 1.5, 0.25]}
      colour: "#2e6fb0"
    - name: car2-floor-pan
      box: {center: [19.25, 2.55, 0.875], size: [4.5, 0.1, 1.25]}
      colour: "#2e6fb0"
    - name: car2-upper-body
      box: {center: [19.25, 2.95, 1.625], size: [4.5, 0.9, 0.25]}
      colour: "#2e6fb0"
    - name: car2-b-pillar
      box: {center: [19.375, 3.65, 1.625], size: [0.15, 0.5, 0.25]}
      colour: "#2e6fb0"
    - name: car2-engine
      box: {center: [17.5, 3.0, 0.875], size: [1.0, 1.0, 1.25]}
      colour: "#2e6fb0"
    - name: car2-trunk
      box: {center: [21.125, 3.05, 0.875], size: [0.75, 1.1, 1.25]}
      colour: "#2e6fb0"
    - name: car2-windshield
      box: {center: [18.05, 3.75, 0.875], size: [0.1, 0.5, 1.25]}
      colour: "#9ec4e0"
    - name: car2-rear-window
      box: {center: [20.75, 3.8, 0.875], size: [0.1, 0.4, 1.25]}
      colour: "#9ec4e0"
    # The roof (now vertical, y in [3.9, 4.0]) around the sunroof, x in [18.75, 19.75] and z in
    # [0.5, 1.25].
    - name: car2-roof-front
      box: {center: [18.375, 3.95, 0.875], size: [0.75, 0.1, 1.25]}
      colour: "#2e6fb0"
    - name: car2-roof-rear
      box: {center: [20.25, 3.95, 0.875], size: [1.0, 0.1, 1.25]}
      colour: "#2e6fb0"
    - name: car2-roof-below-sunroof
      box: {center: [19.25, 3.95, 0.375], size: [1.0, 0.1, 0.25]}
      colour: "#2e6fb0"
    - name: car2-roof-above-sunroof
      box: {center: [19.25, 3.95, 1.375], size: [1.0, 0.1, 0.25]}
      colour: "#2e6fb0"

    # Rubble: concrete chunks, heaps (spheres half in the ground) and fallen panels.
    - {name: rubble-heap-entry, sphere: {center: [9.0, 4.0, 0.0], radius: 0.9}, colour: "#7d6e5c"}
    - {name: rubble-heap-east, sphere: {center: [23.5, 3.0, 0.0], radius: 1.2}, colour: "#7d6e5c"}
    - {name: rubble-heap-north, sphere: {center: [8.5, 12.0, 0.0], radius: 1.0}, colour: "#7d6e5c"}
    - name: rubble-block-1
      box: {center: [12.0, 3.0, 0.3], size: [1.5, 1.0, 0.6], yaw_deg: 25}
      colour: "#7d6e5c"
    - name: rubble-block-2
      box: {center: [14.5, 4.2, 0.2], size: [0.8, 0.6, 0.4], yaw_deg: -40}
      colour: "#7d6e5c"
    - name: rubble-block-3
      box: {center: [25.0, 6.0, 0.5], size: [2.0, 1.5, 1.0], yaw_deg: 15}
      colour: "#7d6e5c"
    - name: rubble-under-floor2
      box: {center: [11.0, 12.0, 0.25], size: [2.0, 6.0, 0.5], yaw_deg: 5}
      colour: "#7d6e5c"
    - name: fallen-panel
      box: {center: [13.0, 2.4, 0.4], size: [2.5, 0.3, 0.8], yaw_deg: 20}
      colour: "#9a9a94"

# The UGV's stop in front of car 2's sunroof, facing it (-y).
ugv:
  position: [19.25, 5.4, 0.0]
  yaw_deg: -90
  reel_offset: [-0.2, 0.0, 0.45]

uav:
  # Flight tolerance: the airframe (body_radius, what collides in the simulator) plus 0.3 m for
  # the hover to stray, the Fotokite's hover stability being 0.2 to 0.4 m [Xiao2018loc: reported
  # results] (docs/architecture.md, departure 17).
  radius: 0.5
  body_radius: 0.2
  max_tether_length: 10.0

tasks:
  - {name: inspect-car-1, affordance: reachability, point: [15.3, 6.85, 2.5], heading_deg: 90}
  - {name: insert-car-2, affordance: manipulability, point: [19.25, 3.7, 0.875], heading_deg: -90}

# The viewpoint study that values views of the tasks (data/viewpoint-study/README.md).
viewpoint_study:
  viewpoints: ../data/viewpoint-study/viewpoints.csv
  trials: ../data/viewpoint-study/trials.csv

# Risk: no `risk:` section, so the default field profile (config/risk-field.yaml). The paper
# publishes no risk figure for this deployment to reproduce, and a collapsed building is the
# kind of site that profile is for; `risk: {profile: paper}` plans it with the paper's
# magnitudes (docs/architecture.md, "Risk profiles").
