# heading_deg, not heading
sea:
  changes:
    - {at_s: 30, heading: 60}
