# Case 4: Case 1 with white noise added to the position loop's input (Section 5.2).
# Paper, CE %: PI 85.3, ADRC 91.3, MPTP 93.3, PSO-MPTP 94.1.
#
# The sensor noise keys are added with the drive issue; until then this case runs
# exactly as Case 1.
extends: case1.yaml
