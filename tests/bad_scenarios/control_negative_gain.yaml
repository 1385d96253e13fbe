# a negative proportional gain
control:
  controller: pi
  pi:
    kp_1ps: -20
