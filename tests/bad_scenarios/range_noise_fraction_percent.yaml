# 5 % is 0.05
sensors:
  noise_fraction: 5
