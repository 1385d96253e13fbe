# Case 5: Case 2 with white noise added to the position loop's input (Section 5.2).
# Paper, CE %: PI 85.9, ADRC 91.9, MPTP 92.9, PSO-MPTP 94.8.
#
# The sensor noise keys are added with the drive issue; until then this case runs
# exactly as Case 2.
extends: case2.yaml
