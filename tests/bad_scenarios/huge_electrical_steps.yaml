# 1e6 x 1000 electrical steps per simulated second
drive:
  current_loop:
    rate_Hz: 1000000
    substeps_per_period: 1000
  speed_loop:
    rate_Hz: 100000
