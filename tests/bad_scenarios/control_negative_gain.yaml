# a negative proportional gain
control:
  controller: pi
  pi:
    kp_1_s: -20
