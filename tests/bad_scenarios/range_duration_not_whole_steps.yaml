# 10000.5 steps of 1 ms
duration_s: 10.0005
