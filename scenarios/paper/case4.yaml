# Case 4: Case 1 with white noise added to the position loop's input (Section 5.2).
# Paper, CE %: PI 85.3, ADRC 91.3, MPTP 93.3, PSO-MPTP 94.1.
extends: case1.yaml

# The paper gives no noise level. A motion reference unit's usual heave accuracy is
# 5 cm or 5 %, whichever is greater, on the paper's white noise on dZ: sigma =
# max(0.05 m, 0.05 x the std of the passive run's boom-tip heave dZ).
sensors:
  noise_sigma_m: 0.05
  noise_fraction: 0.05
