commands:
  - {at: 1, command: emergency_stop}
  - {at: 2, command: clear_emergency_stop}
  - {at: 3, command: motor_stop, confirmed: true}
