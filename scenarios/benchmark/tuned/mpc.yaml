# heavesim tune: the gains of mpc for hs2_tp8_h90_spread_d20 (scenario hash 744998ceeb4a18e3)
# rule: the highest mean CE over the training seeds among the gains whose every run ends with
#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: deviation); a failed run or a
#   violation makes the gains infeasible, never a CE (docs/comparisons.md)
# training seeds: 1..3 (report a comparison on other seeds, e.g. compare --seeds 4..13)
# search: a grid of 5 values a factor 4 apart per gain around the scenario's own, then Brent's
#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor 4 either side, 8 evaluations each, the bracket moved on
#   (up to 3 times) while the best lies at its edge
# scores, mean CE % over the training seeds, in the order evaluated:
#   r_weight=0.005909375: 85.5672
#   r_weight=0.0236375: 85.5735
#   r_weight=0.09455: 85.5879
#   r_weight=0.3782: 85.6270
#   r_weight=1.5128: 85.6867
#   r_weight=6.0512: 85.7666
#   r_weight=2.0984983: 85.7034
#   r_weight=4.0379672: 85.7430
#   r_weight=5.184874: 85.7584
#   r_weight=5.7044047: 85.7637
#   r_weight=5.9163147: 85.7655
#   r_weight=5.9993192: 85.7662
#   r_weight=6.0313305: 85.7665
#   r_weight=6.0436028: 85.7665
#   r_weight=24.2048: 85.1438
#   r_weight=8.3939932: 85.7736
#   r_weight=4.3622891: 85.7479
#   r_weight=6.3810851: 85.7689
#   r_weight=8.4546381: 85.7735
#   r_weight=7.8472819: 85.7739
#   r_weight=7.2511897: 85.7729
#   r_weight=7.9980058: 85.7739
#   r_weight=7.9390209: 85.7739
# chosen: r_weight=7.9390209, mean CE 85.7739 % (seeds 87.8989 85.0893 84.3335)
# use: heavesim run THIS_FILE, or on another scenario --set control.mpc.r_weight=7.939020867524958
extends: ../hs2_tp8_h90_spread_d20.yaml
control:
  controller: mpc
  mpc:
    r_weight: 7.939020867524958
