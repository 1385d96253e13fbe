# at 90 deg the load would hang level with the boom tip
rope:
  initial_alpha_deg: 90
