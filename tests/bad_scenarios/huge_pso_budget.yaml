# 1e9 cost evaluations every control period
control:
  controller: pso-mptp
  pso:
    swarm_size: 10000
    iterations: 100000
