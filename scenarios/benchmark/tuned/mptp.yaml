# heavesim tune: the gains of mptp for hs2_tp8_h90_spread_d20 (scenario hash 9bf6a40557e90dcc)
# rule: the highest mean CE over the training seeds among the gains whose every run ends with
#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: deviation); a failed run or a
#   violation makes the gains infeasible, never a CE (docs/comparisons.md)
# training seeds: 1..3 (report a comparison on other seeds, e.g. compare --seeds 4..13)
# search: a grid of 5 values a factor 4 apart per gain around the scenario's own, then Brent's
#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor 4 either side, 8 evaluations each, the bracket moved on
#   (up to 3 times) while the best lies at its edge
# scores, mean CE % over the training seeds, in the order evaluated:
#   r_weight=0.00179375: 85.7538
#   r_weight=0.007175: 85.7538
#   r_weight=0.0287: 85.7538
#   r_weight=0.1148: 85.7536
#   r_weight=0.4592: 85.7529
#   r_weight=0.0024882214: 85.7538
#   r_weight=0.0012931082: 85.7538
#   r_weight=0.0009993779: 85.7538
#   r_weight=0.00073585958: 85.7538
#   r_weight=0.00060902725: 85.7538
#   r_weight=0.00054182639: 85.7538
#   r_weight=0.00050405567: 85.7538
#   r_weight=0.00048204055: 85.7538
#   r_weight=0.0019281622: 85.7538
#   r_weight=0.00066866822: 85.7538
#   r_weight=0.00034750137: 85.7538
#   r_weight=0.00026610214: 85.7538
#   r_weight=0.00019662675: 85.7538
#   r_weight=0.00016309076: 85.7538
#   r_weight=0.00014529037: 85.7538
#   r_weight=0.00013527456: 85.7538
#   r_weight=0.00012943278: 85.7538
#   r_weight=0.00051773113: 85.7538
#   r_weight=0.0001795442: 85.7538
#   r_weight=9.3307644e-05: 85.7538
#   r_weight=7.1526081e-05: 85.7538
#   r_weight=5.2830501e-05: 85.7538
#   r_weight=4.3809067e-05: 85.7538
#   r_weight=3.9021596e-05: 85.7538
#   r_weight=3.6328149e-05: 85.7538
#   r_weight=3.4757301e-05: 85.7538
#   r_weight=0.00013902921: 85.7538
#   r_weight=4.8213999e-05: 85.7538
#   r_weight=2.5056418e-05: 85.7538
#   r_weight=1.9051108e-05: 85.7538
#   r_weight=1.4115458e-05: 85.7538
#   r_weight=1.1727659e-05: 85.7538
#   r_weight=1.0458507e-05: 85.7538
#   r_weight=9.7437849e-06: 85.7538
#   r_weight=9.9220948e-06: 85.7538
# chosen: r_weight=9.7437849e-06, mean CE 85.7538 % (seeds 87.8251 85.0472 84.3892)
# use: heavesim run THIS_FILE, or on another scenario --set control.mptp.r_weight=9.743784947106322e-06
extends: ../hs2_tp8_h90_spread_d20.yaml
control:
  controller: mptp
  mptp:
    r_weight: 9.743784947106322e-06
