# heavesim tune: the gains of mptp for hs2_tp8_h90_spread_d20 (scenario hash 9bf6a40557e90dcc)
# rule: the highest mean CE over the training seeds among the gains whose every run ends with
#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: deviation); a failed run or a
#   violation makes the gains infeasible, never a CE (docs/comparisons.md)
# training seeds: 1..3 (report a comparison on other seeds, e.g. compare --seeds 4..13)
# search: a grid of 5 values a factor 4 apart per gain around the scenario's own, then Brent's
#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor 4 either side, 8 evaluations each, the bracket moved on
#   (up to 3 times) while the best lies at its edge
# scores, mean CE % over the training seeds, in the order evaluated:
#   r_weight=0.00179375: 85.5928
#   r_weight=0.007175: 85.5928
#   r_weight=0.0287: 85.5927
#   r_weight=0.1148: 85.5925
#   r_weight=0.4592: 85.5919
#   r_weight=0.0024882214: 85.5928
#   r_weight=0.0012931082: 85.5928
#   r_weight=0.00098584347: 85.5928
#   r_weight=0.00072968445: 85.5928
#   r_weight=0.00060586353: 85.5928
#   r_weight=0.00054008512: 85.5928
#   r_weight=0.00050305391: 85.5928
#   r_weight=0.00048144825: 85.5928
#   r_weight=0.001925793: 85.5928
#   r_weight=0.00066784659: 85.5928
#   r_weight=0.00034707437: 85.5928
#   r_weight=0.00026367982: 85.5928
#   r_weight=0.00019542681: 85.5928
#   r_weight=0.00016239864: 85.5928
#   r_weight=0.00014484095: 85.5928
#   r_weight=0.00013495241: 85.5928
#   r_weight=0.00012918151: 85.5928
#   r_weight=0.00051672604: 85.5928
#   r_weight=0.00017919565: 85.5928
#   r_weight=9.3126504e-05: 85.5928
#   r_weight=7.0612078e-05: 85.5928
#   r_weight=5.2373354e-05: 85.5928
#   r_weight=4.3542061e-05: 85.5928
#   r_weight=3.8845595e-05: 85.5928
#   r_weight=3.6199917e-05: 85.5928
#   r_weight=3.4655693e-05: 85.5928
#   r_weight=0.00013862277: 85.5928
#   r_weight=4.8073051e-05: 85.5928
#   r_weight=2.4983169e-05: 85.5928
#   r_weight=1.8559886e-05: 85.5928
#   r_weight=1.3873875e-05: 85.5928
#   r_weight=1.1590232e-05: 85.5928
#   r_weight=1.037099e-05: 85.5928
#   r_weight=9.6824781e-06: 85.5928
#   r_weight=1.0156656e-05: 85.5928
# chosen: r_weight=1.0156656e-05, mean CE 85.5928 % (seeds 87.6541 84.9226 84.2016)
# use: heavesim run THIS_FILE, or on another scenario --set control.mptp.r_weight=1.0156656412880757e-05
extends: ../hs2_tp8_h90_spread_d20.yaml
control:
  controller: mptp
  mptp:
    r_weight: 1.0156656412880757e-05
