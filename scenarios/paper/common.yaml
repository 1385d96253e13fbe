# Shared by the eight cases of the seed paper's Section 5. Every case extends this file
# (directly or through another case) and changes only what the paper changes.
#
# The paper's Section 5: "regular waves are in a level 4 sea state: U_T = 8 m/s, and
# phi = 45 deg", a 25 m rope. Everything the paper does not give (barge, crane, payload,
# added mass, damping, rates) keeps the defaults documented in scenarios/README.md.

# the paper's time plots run 60 s
duration_s: 60

sea:
  model: regular
  # Formula (1) at 8 m/s: a = 2.46 m (taken as the amplitude), T_w = 7.571 s
  wind_speed_mps: 8
  heading_deg: 45

rope:
  length_m: 25
  # the paper's V: positive pays out (lowers the load)
  speed_mps: 0
