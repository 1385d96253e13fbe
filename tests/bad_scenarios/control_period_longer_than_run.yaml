# a control period longer than the run
duration_s: 1
control:
  controller: pi
  period_s: 2
