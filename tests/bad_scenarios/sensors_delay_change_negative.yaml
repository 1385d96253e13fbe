# a negative delay
sensors:
  delay_changes:
    - {at_s: 30, delay_s: -0.05}
