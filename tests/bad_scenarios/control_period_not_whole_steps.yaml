# 12.5 physics steps per control period
control:
  controller: pi
  period_s: 0.0125
