# Case 6: Case 3 with white noise added to the position loop's input (Section 5.2).
# Paper, CE %: PI 87.0, ADRC 91.0, MPTP 93.0, PSO-MPTP 94.2.
extends: case3.yaml

# The paper gives no noise level. A motion reference unit's usual heave accuracy is
# 5 cm or 5 %, whichever is greater, on the paper's white noise on dZ: sigma =
# max(0.05 m, 0.05 x the std of the passive run's boom-tip heave dZ).
sensors:
  noise_sigma_m: 0.05
  noise_fraction: 0.05
