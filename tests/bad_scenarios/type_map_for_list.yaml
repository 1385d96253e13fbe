# sea.changes is a list of maps; this is one map
sea:
  changes: {at_s: 30, heading_deg: 60}
