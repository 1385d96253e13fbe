# lqr is not a controller
control:
  controller: lqr
