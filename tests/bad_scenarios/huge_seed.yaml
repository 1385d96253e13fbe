# 2^64 does not fit a 64-bit seed
seed: 18446744073709551616
