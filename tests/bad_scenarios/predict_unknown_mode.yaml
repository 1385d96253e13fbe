# kalman is not a predictor
predict:
  mode: kalman
