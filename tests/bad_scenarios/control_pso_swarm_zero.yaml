# a swarm of no particles
control:
  controller: pso-mptp
  pso:
    swarm_size: 0
