# heavesim tune: the gains of adrc for hs2_tp8_h90_spread_d20 (scenario hash 2b53b4d10fe7fd23)
# rule: the highest mean CE over the training seeds among the gains whose every run ends with
#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: deviation); a failed run or a
#   violation makes the gains infeasible, never a CE (docs/comparisons.md)
# training seeds: 1..3 (report a comparison on other seeds, e.g. compare --seeds 4..13)
# search: a grid of 5 values a factor 4 apart per gain around the scenario's own, then Brent's
#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor 4 either side, 8 evaluations each, the bracket moved on
#   (up to 3 times) while the best lies at its edge
# scores, mean CE % over the training seeds, in the order evaluated:
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=5: 87.9981
#   controller_bandwidth_radps=5 observer_bandwidth_radps=5: 86.2455
#   controller_bandwidth_radps=20 observer_bandwidth_radps=5: 85.7091
#   controller_bandwidth_radps=80 observer_bandwidth_radps=5: 85.5776
#   controller_bandwidth_radps=320 observer_bandwidth_radps=5: infeasible (seed 1 3502 W / 0 dW violations; seed 2 3649 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=20: 88.0460
#   controller_bandwidth_radps=5 observer_bandwidth_radps=20: 86.2805
#   controller_bandwidth_radps=20 observer_bandwidth_radps=20: 85.7286
#   controller_bandwidth_radps=80 observer_bandwidth_radps=20: 85.5944
#   controller_bandwidth_radps=320 observer_bandwidth_radps=20: infeasible (seed 1 3659 W / 0 dW violations; seed 2 3515 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=80: 88.0579
#   controller_bandwidth_radps=5 observer_bandwidth_radps=80: 86.2868
#   controller_bandwidth_radps=20 observer_bandwidth_radps=80: infeasible (seed 1 2147 W / 0 dW violations; seed 2 2227 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=80 observer_bandwidth_radps=80: infeasible (seed 1 2572 W / 0 dW violations; seed 2 3254 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=320 observer_bandwidth_radps=80: infeasible (seed 1 3772 W / 0 dW violations; seed 2 3563 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=320: 89.1948
#   controller_bandwidth_radps=5 observer_bandwidth_radps=320: 85.4171
#   controller_bandwidth_radps=20 observer_bandwidth_radps=320: infeasible (seed 1 2003 W / 0 dW violations; seed 2 2912 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=80 observer_bandwidth_radps=320: infeasible (seed 1 3689 W / 0 dW violations; seed 2 3219 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=320 observer_bandwidth_radps=320: infeasible (seed 1 3764 W / 0 dW violations; seed 2 3578 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=1.25 observer_bandwidth_radps=1280: 89.7927
#   controller_bandwidth_radps=5 observer_bandwidth_radps=1280: 85.6736
#   controller_bandwidth_radps=20 observer_bandwidth_radps=1280: infeasible (seed 1 2072 W / 0 dW violations; seed 2 2917 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=80 observer_bandwidth_radps=1280: infeasible (seed 1 3599 W / 0 dW violations; seed 2 3503 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=320 observer_bandwidth_radps=1280: infeasible (seed 1 3765 W / 0 dW violations; seed 2 3577 W / 0 dW violations; 1 more seeds)
#   controller_bandwidth_radps=5 observer_bandwidth_radps=1280: 85.6804
#   controller_bandwidth_radps=1.7339522 observer_bandwidth_radps=1280: 89.1285
#   controller_bandwidth_radps=0.90112067 observer_bandwidth_radps=1280: 90.1942
#   controller_bandwidth_radps=0.53041437 observer_bandwidth_radps=1280: 89.7499
#   controller_bandwidth_radps=0.84551012 observer_bandwidth_radps=1280: 90.2637
#   controller_bandwidth_radps=0.76511434 observer_bandwidth_radps=1280: 90.1379
#   controller_bandwidth_radps=0.84035449 observer_bandwidth_radps=1280: 90.1261
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=1280: 90.2798
#   controller_bandwidth_radps=0.86225058 observer_bandwidth_radps=1280: 90.1500
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=5120: 90.0760
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=1775.567: 90.1058
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=922.74757: 90.1163
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=409.19013: 90.0456
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=676.37673: 90.1445
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=558.23803: 90.1399
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=647.9244: 90.2874
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=614.80711: 90.0555
#   controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=635.06922: 90.0854
# chosen: controller_bandwidth_radps=0.86633443 observer_bandwidth_radps=647.9244, mean CE 90.2874 % (seeds 91.7221 89.7606 89.3794)
# use: heavesim run THIS_FILE, or on another scenario --set control.adrc.controller_bandwidth_radps=0.8663344262724308 --set control.adrc.observer_bandwidth_radps=647.9243995808453
extends: ../hs2_tp8_h90_spread_d20.yaml
control:
  controller: adrc
  adrc:
    controller_bandwidth_radps: 0.8663344262724308
    observer_bandwidth_radps: 647.9243995808453
