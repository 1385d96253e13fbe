# a THz PWM
drive:
  current_loop:
    rate_Hz: 1.0e12
