# a row every 1e303 steps: beyond any step counter
physics:
  output_rate_Hz: 1e-300
