# the second seed would silently win or lose
seed: 1
duration_s: 60
seed: 2
