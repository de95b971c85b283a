commands:
  - {at: 5, command: assist, task: grasp-sensor}
  - {at: 9, command: choose_viewpoint, runner_up: 2}
  - {at: 12, command: choose_viewpoint, viewpoint: [4.95, 2.25, 1.55]}
