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

rope:
  length_m: 25
  # the paper cases' 16 mm wire rope (scenarios/paper/common.yaml says why a drive needs it)
  axial_stiffness_N: 1.2e7
  axial_damping_ratio: 0.05

# the payload the default drive is sized for (src/drive/drive_params.h): the 10 t default
# needs a hover current of 262 A from a 50 A drive, so every built-in controller would fault
payload:
  mass_kg: 1000
  size_m: [1, 1, 1]
