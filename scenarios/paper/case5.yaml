# Case 5: Case 2 with white noise added to the position loop's input (Section 5.2).
# Paper, CE %: PI 85.9, ADRC 91.9, MPTP 92.9, PSO-MPTP 94.8.
extends: case2.yaml

# The paper gives no noise level. A motion reference unit's usual heave accuracy is
# 5 cm or 5 %, whichever is greater, on the paper's white noise on dZ: sigma =
# max(0.05 m, 0.05 x the std of the passive run's boom-tip heave dZ).
sensors:
  noise_sigma_m: 0.05
  noise_fraction: 0.05
