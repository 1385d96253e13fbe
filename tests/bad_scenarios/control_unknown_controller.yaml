# mpc is not a controller
control:
  controller: mpc
