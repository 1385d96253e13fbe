# The worked campaign's base case: the default 1 t payload on 25 m of 16 mm wire,
# under a long-crested JONSWAP sea. The campaign (lift25.campaign.yaml) sets Hs, Tp, heading and
# the controller; everything else is this file's.
extends: ../irregular/jonswap_hs2.yaml

# 120 s per case (about 15 peak periods at Tp 8 s) keeps the worked example to minutes
# on 2 cores; operability studies use 20 to 30 minutes per sea state (DNV-ST-N001), give
# `set: {duration_s: 1200}` in the campaign for that
duration_s: 120

sea:
  # long-crested (one direction), 32 components: the heading axis then says what it says
  components: 32
  spreading_s: 0
  directions: 1

rope:
  length_m: 25
  # the 16 mm wire (scenarios/README.md): a slack rope that re-tautens gives a finite
  # snap load that the criteria can judge, where the inextensible rope gives an impulse
  axial_stiffness_N: 1.2e7
  # its minimum breaking load (6x36WS-IWRC, grade 1960, EN 12385-4: 0.356 d^2 R_r): a
  # tension above it parts the rope, a case that fails (status rope_parted)
  mbl_N: 1.786e5
