# heavesim tune: the gains of adrc for hs2_tp8_h90_spread_d20 (scenario hash 2b53b4d10fe7fd23)
# rule: the highest mean CE over the training seeds among the gains whose every run ends with
#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: deviation); a failed run or a
#   violation makes the gains infeasible, never a CE (docs/comparisons.md)
# training seeds: 1..3 (report a comparison on other seeds, e.g. compare --seeds 4..13)
# search: a grid of 5 values a factor 4 apart per gain around the scenario's own, then Brent's
#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor 4 either side, 8 evaluations each, the bracket moved on
#   (up to 3 times) while the best lies at its edge
# scores, mean CE % over the training seeds, in the order evaluated:
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=5: 88.0186
#   controller_bandwidth_radps=5 observer_bandwidth_radps=5: 86.2699
#   controller_bandwidth_radps=20 observer_bandwidth_radps=5: 85.7345
#   controller_bandwidth_radps=80 observer_bandwidth_radps=5: 85.6039
#   controller_bandwidth_radps=320 observer_bandwidth_radps=5: infeasible (seed 1 3473 W / 0 dW violations; seed 2 3666 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=20: 88.0659
#   controller_bandwidth_radps=5 observer_bandwidth_radps=20: 86.3045
#   controller_bandwidth_radps=20 observer_bandwidth_radps=20: 85.7538
#   controller_bandwidth_radps=80 observer_bandwidth_radps=20: 85.6199
#   controller_bandwidth_radps=320 observer_bandwidth_radps=20: infeasible (seed 1 3670 W / 0 dW violations; seed 2 3530 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=80: 88.0777
#   controller_bandwidth_radps=5 observer_bandwidth_radps=80: 86.3108
#   controller_bandwidth_radps=20 observer_bandwidth_radps=80: infeasible (seed 1 2235 W / 0 dW violations; seed 2 2236 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=80 observer_bandwidth_radps=80: infeasible (seed 1 2581 W / 0 dW violations; seed 2 3278 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=320 observer_bandwidth_radps=80: infeasible (seed 1 3606 W / 0 dW violations; seed 2 3617 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=320: 88.4959
#   controller_bandwidth_radps=5 observer_bandwidth_radps=320: 85.4893
#   controller_bandwidth_radps=20 observer_bandwidth_radps=320: infeasible (seed 1 2053 W / 0 dW violations; seed 2 2725 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=80 observer_bandwidth_radps=320: infeasible (seed 1 3698 W / 0 dW violations; seed 2 3319 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=320 observer_bandwidth_radps=320: infeasible (seed 1 3761 W / 0 dW violations; seed 2 3579 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=1280: 89.6273
#   controller_bandwidth_radps=5 observer_bandwidth_radps=1280: 85.7530
#   controller_bandwidth_radps=20 observer_bandwidth_radps=1280: infeasible (seed 1 2055 W / 0 dW violations; seed 2 2979 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=80 observer_bandwidth_radps=1280: infeasible (seed 1 3709 W / 0 dW violations; seed 2 3560 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=320 observer_bandwidth_radps=1280: infeasible (seed 1 3764 W / 0 dW violations; seed 2 3569 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=5 observer_bandwidth_radps=1280: 85.7933
#   controller_bandwidth_radps=1.7339522 observer_bandwidth_radps=1280: 88.9619
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=1280: 90.1192
#   controller_bandwidth_radps=0.60131801 observer_bandwidth_radps=1280: 89.8936
#   controller_bandwidth_radps=0.8357615 observer_bandwidth_radps=1280: 90.0717
#   controller_bandwidth_radps=1.1570667 observer_bandwidth_radps=1280: 89.8653
#   controller_bandwidth_radps=0.99141406 observer_bandwidth_radps=1280: 90.0054
#   controller_bandwidth_radps=0.89384716 observer_bandwidth_radps=1280: 90.0757
#   controller_bandwidth_radps=0.93459595 observer_bandwidth_radps=1280: 90.0732
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=5120: 90.0404
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=1775.567: 90.0362
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=3416.5772: 90.0268
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=4386.9902: 90.0404
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=4739.3449: 90.0404
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=4601.5349: 90.0404
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=4518.3748: 90.0404
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=4467.7322: 90.0404
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=4436.7176: 90.0404
# chosen: controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=1280, mean CE 90.1192 % (seeds 91.6837 89.2665 89.4074)
# use: heavesim run THIS_FILE, or on another scenario --set control.adrc.controller_bandwidth_radps=0.9011206726093096 --set control.adrc.observer_bandwidth_radps=1280
extends: ../hs2_tp8_h90_spread_d20.yaml
control:
  controller: adrc
  adrc:
    controller_bandwidth_radps: 0.9011206726093096
    observer_bandwidth_radps: 1280
