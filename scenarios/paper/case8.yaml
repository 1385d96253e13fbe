# Case 8: Case 2 with the PMSM parameters changing at t = 30 s
# (R_s 4 -> 5 ohm, L_d = L_q 0.07 -> 0.08 mH).
# Paper, CE %: PI 90.1, ADRC 94.3, MPTP 98.8, PSO-MPTP 99.7.
#
# The PMSM parameter change comes with the drive issue; until then this case runs
# exactly as Case 2.
extends: case2.yaml
