# delay changes come in time order
sensors:
  delay_changes:
    - {at_s: 30, delay_s: 0.05}
    - {at_s: 10, delay_s: 0.1}
