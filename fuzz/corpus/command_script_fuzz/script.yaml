commands:
  - {at: 5, command: hold}
  - {at: 8.5, command: go}
  - {at: 20, command: return}
