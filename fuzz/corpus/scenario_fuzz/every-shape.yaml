name: test
map:
  bounds: {min: [0, 0, -0.1], max: [4, 3, 2]}
  resolution: 0.1
  visibility: {rays: 32, max_range: 6.0}
  objects:
    - {name: floor, ground: {height: 0.0}}
    - name: column
      box: {center: [2, 1.5, 1], size: [0.4, 0.4, 2], yaw_deg: 90}
      colour: "#1f5fd0"
      tether_contact: true
    - {name: bin, cylinder: {base: [1, 1, 0], radius: 0.2, height: 0.6}}
    - {name: ball, sphere: {center: [3, 2, 0.5], radius: 0.3}}
    - {name: scan, file: {path: scans/rubble.pcd, offset: [1, 0, 0]}}
ugv:
  position: [0.5, 1.5, 0]
  yaw_deg: 90
  reel_offset: [-0.2, 0, 0.45]
uav:
  radius: 0.25
  max_tether_length: 8
  max_elevation_rate: 0.25
  max_azimuth_rate: 0.2
  max_yaw_rate: 0.4
  max_gimbal_rate: 0.3
  max_reel_rate: 0.5
tasks:
  - {name: reach, affordance: reachability, point: [3, 1, 0.5], heading_deg: 45}
  - {name: pass, affordance: passability, point: [1, 2, 0.5]}
