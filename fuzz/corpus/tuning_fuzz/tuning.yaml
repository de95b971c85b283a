loop: {realtime_priority: 0}
recorder: {queue: 4096, drain_period: 0.2, chunk_size: 65536, zstd_level: 5}
mission: {fault_hold_seconds: 2, plan_deadline: 10}
executor: {telemetry_timeout: 0.3}
follower:
  acceptance_radius: 0.3
  position: {length: {proportional: 0.3}, elevation: {proportional: 0.3, integral: 0.01}}
  view: {yaw_gain: 0.5}
sim: {gust_rate: 0.1, angle_noise: 0.01}
