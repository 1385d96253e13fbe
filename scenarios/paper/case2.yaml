# Case 2: L = 25 m, V = 0.2 m/s; the load is lowered at constant speed.
# Paper, CE %: PI 94.3, ADRC 95.3, MPTP 99.0, PSO-MPTP 99.8; load heave up to ~10.5 m.
# Over 60 s the rope pays out about 12 m, to about 37 m.
extends: common.yaml

rope:
  speed_mps: 0.2
  # a 16 mm steel wire rope, not the paper's inextensible one (Cases 5, 7 and 8 extend
  # this case and share it): the module goes slack in the splash zone, and the
  # inextensible rope's re-tautening is an impulse over one physics step with no finite
  # force (scenarios/README.md, "A snap on the inextensible rope"); the wire's EA gives
  # the snap its load (3.5 Hz on 25 m with 1 t). The paper's rope is
  # --set rope.axial_stiffness_N=0 --set rope.mbl_N=0.
  axial_stiffness_N: 1.2e7
  # the wire's minimum breaking load (6x36WS-IWRC, rope grade 1960, EN 12385-4):
  # 0.356 x 16^2 x 1960 N = 178.6 kN; a tension above it parts the rope (rope_parted)
  mbl_N: 1.786e5
