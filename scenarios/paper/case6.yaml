# Case 6: Case 3 with white noise added to the position loop's input (Section 5.2).
# Paper, CE %: PI 87.0, ADRC 91.0, MPTP 93.0, PSO-MPTP 94.2.
#
# The sensor noise keys are added with the drive issue; until then this case runs
# exactly as Case 3.
extends: case3.yaml
