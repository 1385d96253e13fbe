# heavesim tune: the gains of pi for hs2_tp8_h90_spread_d20 (scenario hash 6e98da01b69d9112)
# rule: the highest mean CE over the training seeds among the gains whose every run ends with
#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: deviation); a failed run or a
#   violation makes the gains infeasible, never a CE (docs/comparisons.md)
# training seeds: 1..3 (report a comparison on other seeds, e.g. compare --seeds 4..13)
# search: a grid of 5 values a factor 4 apart per gain around the scenario's own, then Brent's
#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor 4 either side, 8 evaluations each, the bracket moved on
#   (up to 3 times) while the best lies at its edge
# scores, mean CE % over the training seeds, in the order evaluated:
#   kp_1ps=1.25 ki_1ps2=6.25: 73.9597
#   kp_1ps=5 ki_1ps2=6.25: 85.2406
#   kp_1ps=20 ki_1ps2=6.25: 88.2306
#   kp_1ps=80 ki_1ps2=6.25: infeasible (seed 2 2179 W / 0 dW violations)
#   kp_1ps=320 ki_1ps2=6.25: infeasible (seed 1 3461 W / 0 dW violations; seed 2 3560 W / 0 dW violations; 1 more seeds)
#   kp_1ps=1.25 ki_1ps2=25: 84.9208
#   kp_1ps=5 ki_1ps2=25: 85.3036
#   kp_1ps=20 ki_1ps2=25: 86.4135
#   kp_1ps=80 ki_1ps2=25: infeasible (seed 2 2232 W / 0 dW violations)
#   kp_1ps=320 ki_1ps2=25: infeasible (seed 1 3675 W / 0 dW violations; seed 2 3559 W / 0 dW violations; 1 more seeds)
#   kp_1ps=1.25 ki_1ps2=100: 85.4985
#   kp_1ps=5 ki_1ps2=100: 85.5222
#   kp_1ps=20 ki_1ps2=100: 85.6035
#   kp_1ps=80 ki_1ps2=100: infeasible (seed 2 2252 W / 0 dW violations)
#   kp_1ps=320 ki_1ps2=100: infeasible (seed 1 3572 W / 0 dW violations; seed 2 3554 W / 0 dW violations; 1 more seeds)
#   kp_1ps=1.25 ki_1ps2=400: infeasible (seed 1 3540 W / 0 dW violations; seed 2 3253 W / 0 dW violations; 1 more seeds)
#   kp_1ps=5 ki_1ps2=400: 85.5442
#   kp_1ps=20 ki_1ps2=400: 85.5509
#   kp_1ps=80 ki_1ps2=400: infeasible (seed 2 2850 W / 0 dW violations; seed 3 2888 W / 0 dW violations)
#   kp_1ps=320 ki_1ps2=400: infeasible (seed 1 3692 W / 0 dW violations; seed 2 3588 W / 0 dW violations; 1 more seeds)
#   kp_1ps=1.25 ki_1ps2=1600: infeasible (seed 1 3508 W / 0 dW violations; seed 2 3528 W / 0 dW violations; 1 more seeds)
#   kp_1ps=5 ki_1ps2=1600: infeasible (seed 1 3756 W / 0 dW violations; seed 2 3581 W / 0 dW violations; 1 more seeds)
#   kp_1ps=20 ki_1ps2=1600: infeasible (seed 1 2526 W / 0 dW violations; seed 2 3012 W / 0 dW violations; 1 more seeds)
#   kp_1ps=80 ki_1ps2=1600: infeasible (seed 1 2544 W / 0 dW violations; seed 2 3166 W / 0 dW violations; 1 more seeds)
#   kp_1ps=320 ki_1ps2=1600: infeasible (seed 1 3720 W / 0 dW violations; seed 2 3546 W / 0 dW violations; 1 more seeds)
#   kp_1ps=80 ki_1ps2=6.25: infeasible (seed 2 2179 W / 0 dW violations)
#   kp_1ps=27.743235 ki_1ps2=6.25: 87.6947
#   kp_1ps=14.417931 ki_1ps2=6.25: 88.6247
#   kp_1ps=20.000001 ki_1ps2=6.25: 88.2306
#   kp_1ps=9.6210882 ki_1ps2=6.25: 88.4136
#   kp_1ps=13.155291 ki_1ps2=6.25: 88.6676
#   kp_1ps=12.78931 ki_1ps2=6.25: 88.6720
#   kp_1ps=12.588389 ki_1ps2=6.25: 88.6725
#   kp_1ps=12.624629 ki_1ps2=6.25: 88.6725
#   kp_1ps=12.624629 ki_1ps2=25: 86.0195
#   kp_1ps=12.624629 ki_1ps2=8.6697609: 87.9833
#   kp_1ps=12.624629 ki_1ps2=4.5056034: 89.1918
#   kp_1ps=12.624629 ki_1ps2=3.0065901: 89.5789
#   kp_1ps=12.624629 ki_1ps2=2.0817943: 89.7525
#   kp_1ps=12.624629 ki_1ps2=1.7173463: 89.8013
#   kp_1ps=12.624629 ki_1ps2=1.848343: 89.7852
#   kp_1ps=12.624629 ki_1ps2=1.6564671: 89.8083
#   kp_1ps=12.624629 ki_1ps2=1.6199257: 89.8122
#   kp_1ps=12.624629 ki_1ps2=6.4797027: 88.6037
#   kp_1ps=12.624629 ki_1ps2=2.2470989: 89.7264
#   kp_1ps=12.624629 ki_1ps2=1.1677988: 89.8500
#   kp_1ps=12.624629 ki_1ps2=1.3454219: 89.8377
#   kp_1ps=12.624629 ki_1ps2=1.0074098: 89.8583
#   kp_1ps=12.624629 ki_1ps2=0.71127096: 89.8663
#   kp_1ps=12.624629 ki_1ps2=0.70939607: 89.8663
#   kp_1ps=12.624629 ki_1ps2=0.63948205: 89.8669
#   kp_1ps=12.624629 ki_1ps2=0.53709224: 89.8671
# chosen: kp_1ps=12.624629 ki_1ps2=0.53709224, mean CE 89.8671 % (seeds 91.7723 89.2230 88.6059)
# use: heavesim run THIS_FILE, or on another scenario --set control.pi.kp_1ps=12.624628643452633 --set control.pi.ki_1ps2=0.5370922418337154
extends: ../hs2_tp8_h90_spread_d20.yaml
control:
  controller: pi
  pi:
    kp_1ps: 12.624628643452633
    ki_1ps2: 0.5370922418337154
