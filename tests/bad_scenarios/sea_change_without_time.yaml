# every change needs at_s
sea:
  changes:
    - {heading_deg: 60}
