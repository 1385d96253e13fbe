# Case 8: Case 2 with the PMSM parameters changing at t = 30 s
# (R_s 4 -> 5 ohm, L_d = L_q 0.07 -> 0.08 mH).
# Paper, CE %: PI 90.1, ADRC 94.3, MPTP 98.8, PSO-MPTP 99.7.
extends: case2.yaml

# the plant changes; the current loop and the position controllers keep the nominal
# 4 ohm, 0.07 mH model they were designed with (src/drive/README.md)
drive:
  changes:
    - {at_s: 30, R_s_ohm: 5, L_d_H: 0.08e-3, L_q_H: 0.08e-3}
