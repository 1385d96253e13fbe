# 30 000 years of simulated time
duration_s: 1.0e12
