# changes happen during the run
sea:
  changes:
    - {at_s: -5, heading_deg: 60}
