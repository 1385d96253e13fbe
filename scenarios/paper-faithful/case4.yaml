# Faithful reading of Case 4: Case 1 with white noise added to the position loop's input (Section 5.2).
# Paper, CE %: PI 85.3, ADRC 91.3, MPTP 93.3, PSO-MPTP 94.1.
# It extends the strict case and changes only what scenarios/README.md ("The paper's
# comparison read faithfully") lists: Formula (37)'s limits bound the deviation
# W~ = W - W_r (Formulas 22, 36), the drive is sized by the rule of "Sizing the
# drive" for the largest need of the eight cases (Cases 1 and 4: 2.28 m/s, 677 V),
# and the oracle's future is the compensated run's own.
extends: ../paper/case4.yaml

control:
  limits: deviation

# 1.2 x 677 V = 812 V of |u_dq| needs V_dc >= 812 x sqrt(3) = 1406 V; 1410 V gives
# margins of 1.20 on voltage and 1.25 on speed (heavesim size)
drive:
  inverter:
    dc_bus_V: 1410

# the paper's load: a point mass under gravity alone (the 1 t in a 1 m cube of the
# defaults, no buoyancy, added mass, drag or slamming), not the strict cases' steel module
payload:
  size_m: [1, 1, 1]
  hydrodynamics: false

# the oracle reads the passive run's record, as the paper computes its reference one way
# from the crane model (Formula 10) and never from the compensated run (the default
# predict.oracle_record: passive). HeaveSim's own non-causal bound, the compensated run's
# future by fixed-point iteration: --set predict.oracle_record=closed_loop
