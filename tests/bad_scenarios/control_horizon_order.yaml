# Nc cannot exceed Np
control:
  controller: mptp
  mptp:
    prediction_horizon: 10
    control_horizon: 20
