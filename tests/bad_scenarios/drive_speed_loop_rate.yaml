# 10 kHz / 3 kHz is not a whole number of current-loop periods
drive:
  speed_loop:
    rate_Hz: 3000
