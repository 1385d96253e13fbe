# the section is sensors
sensor:
  noise_sigma_m: 0.05
