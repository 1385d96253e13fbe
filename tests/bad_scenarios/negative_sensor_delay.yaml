# a sensor cannot see the future
sensors:
  delay_s: -0.1
