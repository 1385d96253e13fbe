# a row every 3.33 steps: refused, not rounded to a row every 3 ms
physics:
  rate_Hz: 1000
  output_rate_Hz: 300
