# time runs forward
duration_s: -60
