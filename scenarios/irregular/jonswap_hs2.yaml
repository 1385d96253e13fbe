# A short-crested JONSWAP sea, Hs 2 m, Tp 8 s: about the paper's sea state 4, but
# irregular, for runs the paper did not make. 300 s gives some 37 peak periods, enough
# for the compensation statistics to settle.
duration_s: 300

sea:
  model: jonswap
  hs_m: 2
  tp_s: 8
  gamma: 3.3
  components: 64
  # cos-2s spreading over 8 directional bins around the mean heading
  spreading_s: 10
  directions: 8
  heading_deg: 45

# the default payload (1 t in a 1 m cube) on the default inextensible rope: the winch
# drum is a joint of the engine, so the rigid rope's tension, the drum and the load are
# solved together in each step
rope:
  length_m: 25
