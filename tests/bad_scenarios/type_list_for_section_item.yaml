# each change is a map, not a list
sea:
  changes:
    - [30, 60]
