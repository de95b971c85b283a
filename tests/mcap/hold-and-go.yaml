# The recording test's operator: a hold on the way to the task, then go on.
commands:
  - {at: 12, command: hold}
  - {at: 15, command: go}
