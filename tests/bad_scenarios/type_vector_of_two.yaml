# a vector needs three numbers
payload:
  size_m: [1, 1]
