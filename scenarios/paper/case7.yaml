# Case 7: Case 2 with the wave encounter angle changing from pi/4 to pi/3 at t = 30 s.
# Paper, CE %: PI 89.0, ADRC 94.1, MPTP 98.3, PSO-MPTP 99.7; load heave up to ~12.5 m.
extends: case2.yaml

sea:
  changes:
    - {at_s: 30, heading_deg: 60}
