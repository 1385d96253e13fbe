# heavesim tune: the gains of pi for hs2_tp8_h90_spread_d20 (scenario hash 6e98da01b69d9112)
# rule: the highest mean CE over the training seeds among the gains whose every run ends with
#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: deviation); a failed run or a
#   violation makes the gains infeasible, never a CE (docs/comparisons.md)
# training seeds: 1..3 (report a comparison on other seeds, e.g. compare --seeds 4..13)
# search: a grid of 5 values a factor 4 apart per gain around the scenario's own, then Brent's
#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor 4 either side, 8 evaluations each, the bracket moved on
#   (up to 3 times) while the best lies at its edge
# scores, mean CE % over the training seeds, in the order evaluated:
#   kp_1ps=1.25 ki_1ps2=6.25: 73.9698
#   kp_1ps=5 ki_1ps2=6.25: 85.2400
#   kp_1ps=20 ki_1ps2=6.25: 88.2478
#   kp_1ps=80 ki_1ps2=6.25: 86.4090
#   kp_1ps=320 ki_1ps2=6.25: infeasible (seed 1 3687 W / 0 dW violations; seed 2 3558 W / 0 dW violations; 1 more seeds)
#   kp_1ps=1.25 ki_1ps2=25: 84.9468
#   kp_1ps=5 ki_1ps2=25: 85.3271
#   kp_1ps=20 ki_1ps2=25: 86.4348
#   kp_1ps=80 ki_1ps2=25: 86.3073
#   kp_1ps=320 ki_1ps2=25: infeasible (seed 1 3685 W / 0 dW violations; seed 2 3565 W / 0 dW violations; 1 more seeds)
#   kp_1ps=1.25 ki_1ps2=100: 85.5236
#   kp_1ps=5 ki_1ps2=100: 85.5478
#   kp_1ps=20 ki_1ps2=100: 85.6287
#   kp_1ps=80 ki_1ps2=100: infeasible (seed 2 2256 W / 0 dW violations)
#   kp_1ps=320 ki_1ps2=100: infeasible (seed 1 3701 W / 0 dW violations; seed 2 3558 W / 0 dW violations; 1 more seeds)
#   kp_1ps=1.25 ki_1ps2=400: infeasible (seed 1 3567 W / 0 dW violations; seed 2 3406 W / 0 dW violations; 1 more seeds)
#   kp_1ps=5 ki_1ps2=400: 85.5706
#   kp_1ps=20 ki_1ps2=400: 85.5765
#   kp_1ps=80 ki_1ps2=400: infeasible (seed 1 2463 W / 0 dW violations; seed 2 2300 W / 0 dW violations; 1 more seeds)
#   kp_1ps=320 ki_1ps2=400: infeasible (seed 1 3637 W / 0 dW violations; seed 2 3572 W / 0 dW violations; 1 more seeds)
#   kp_1ps=1.25 ki_1ps2=1600: infeasible (seed 1 3777 W / 0 dW violations; seed 2 3568 W / 0 dW violations; 1 more seeds)
#   kp_1ps=5 ki_1ps2=1600: infeasible (seed 1 3597 W / 0 dW violations; seed 2 3539 W / 0 dW violations; 1 more seeds)
#   kp_1ps=20 ki_1ps2=1600: infeasible (seed 1 2511 W / 0 dW violations; seed 2 2950 W / 0 dW violations; 1 more seeds)
#   kp_1ps=80 ki_1ps2=1600: infeasible (seed 1 2469 W / 0 dW violations; seed 2 3268 W / 0 dW violations; 1 more seeds)
#   kp_1ps=320 ki_1ps2=1600: infeasible (seed 1 3720 W / 0 dW violations; seed 2 3546 W / 0 dW violations; 1 more seeds)
#   kp_1ps=80 ki_1ps2=6.25: 86.4090
#   kp_1ps=27.743235 ki_1ps2=6.25: 87.7148
#   kp_1ps=14.417931 ki_1ps2=6.25: 88.6377
#   kp_1ps=9.6210882 ki_1ps2=6.25: 88.4200
#   kp_1ps=13.63311 ki_1ps2=6.25: 88.6681
#   kp_1ps=12.846178 ki_1ps2=6.25: 88.6829
#   kp_1ps=12.597164 ki_1ps2=6.25: 88.6835
#   kp_1ps=12.658015 ki_1ps2=6.25: 88.6835
#   kp_1ps=12.661227 ki_1ps2=6.25: 88.6835
#   kp_1ps=12.661227 ki_1ps2=25: 86.0435
#   kp_1ps=12.661227 ki_1ps2=8.6697609: 87.9989
#   kp_1ps=12.661227 ki_1ps2=4.5056034: 89.1987
#   kp_1ps=12.661227 ki_1ps2=3.0065901: 89.5826
#   kp_1ps=12.661227 ki_1ps2=2.0848407: 89.7543
#   kp_1ps=12.661227 ki_1ps2=1.7179377: 89.8032
#   kp_1ps=12.661227 ki_1ps2=1.8497693: 89.7871
#   kp_1ps=12.661227 ki_1ps2=1.6568196: 89.8101
#   kp_1ps=12.661227 ki_1ps2=1.6201388: 89.8140
#   kp_1ps=12.661227 ki_1ps2=6.480555: 88.6149
#   kp_1ps=12.661227 ki_1ps2=2.2473945: 89.7289
#   kp_1ps=12.661227 ki_1ps2=1.1679524: 89.8516
#   kp_1ps=12.661227 ki_1ps2=1.3452244: 89.8394
#   kp_1ps=12.661227 ki_1ps2=1.0063781: 89.8599
#   kp_1ps=12.661227 ki_1ps2=0.7108564: 89.8679
#   kp_1ps=12.661227 ki_1ps2=0.70709914: 89.8680
#   kp_1ps=12.661227 ki_1ps2=0.63619251: 89.8686
#   kp_1ps=12.661227 ki_1ps2=0.53540993: 89.8688
# chosen: kp_1ps=12.661227 ki_1ps2=0.53540993, mean CE 89.8688 % (seeds 91.7748 89.2182 88.6133)
# use: heavesim run THIS_FILE, or on another scenario --set control.pi.kp_1ps=12.661226566804064 --set control.pi.ki_1ps2=0.5354099295810457
extends: ../hs2_tp8_h90_spread_d20.yaml
control:
  controller: pi
  pi:
    kp_1ps: 12.661226566804064
    ki_1ps2: 0.5354099295810457
