# heavesim tune: the gains of mpc for hs2_tp8_h90_spread_d20 (scenario hash 744998ceeb4a18e3)
# rule: the highest mean CE over the training seeds among the gains whose every run ends with
#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: deviation); a failed run or a
#   violation makes the gains infeasible, never a CE (docs/comparisons.md)
# training seeds: 1..3 (report a comparison on other seeds, e.g. compare --seeds 4..13)
# search: a grid of 5 values a factor 4 apart per gain around the scenario's own, then Brent's
#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor 4 either side, 8 evaluations each, the bracket moved on
#   (up to 3 times) while the best lies at its edge
# scores, mean CE % over the training seeds, in the order evaluated:
#   r_weight=0.005909375: 85.6501
#   r_weight=0.0236375: 85.6837
#   r_weight=0.09455: 85.7494
#   r_weight=0.3782: 85.9023
#   r_weight=1.5128: 86.1331
#   r_weight=6.0512: 86.3315
#   r_weight=2.0984983: 86.1861
#   r_weight=4.0379672: 86.2829
#   r_weight=5.184874: 86.3148
#   r_weight=5.7044047: 86.3255
#   r_weight=5.9163147: 86.3293
#   r_weight=5.9993192: 86.3307
#   r_weight=6.0313305: 86.3312
#   r_weight=6.0436028: 86.3314
#   r_weight=24.2048: 85.7208
#   r_weight=8.3939932: 86.3530
#   r_weight=4.3622891: 86.2932
#   r_weight=6.779644: 86.3418
#   r_weight=10.154503: 86.3489
#   r_weight=8.7033514: 86.3534
#   r_weight=8.7986355: 86.3535
#   r_weight=8.8356108: 86.3535
#   r_weight=8.8317487: 86.3535
# chosen: r_weight=8.8317487, mean CE 86.3535 % (seeds 88.5075 85.5692 84.9837)
# use: heavesim run THIS_FILE, or on another scenario --set control.mpc.r_weight=8.831748651962256
extends: ../hs2_tp8_h90_spread_d20.yaml
control:
  controller: mpc
  mpc:
    r_weight: 8.831748651962256
