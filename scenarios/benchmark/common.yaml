# What every benchmark case shares (scenarios/benchmark/README.md): the default barge, crane,
# rope and payload (1 t in a 1 m cube on 25 m of rope), an irregular JONSWAP sea, a motion
# reference unit for the heave and the causal predictor for every controller, so that each
# controller sees what it would on a real winch: no oracle, no perfect sensor.
# 60 s: 10 s of ramp, then 5 to 8 peak periods; the spread this leaves between seeds is what
# compare --seeds 11..20 puts in each cell's interval.
duration_s: 60

sea:
  model: jonswap
  gamma: 3.3
  components: 64

# Formula (37)'s limits on the deviation W~ = W - W_r, and the 1410 V bus of the faithful
# cases (scenarios/README.md, "The paper's comparison read faithfully"): a drive sized for
# compensating, so that the comparison is of the controllers, not of a voltage limit
control:
  limits: deviation
drive:
  inverter:
    dc_bus_V: 1410

# the causal predictor (ar and harmonic, the better of the two by its recent skill) feeds every
# controller's preview, shifted by the sensors' latency (predict.latency_s, docs/sensors.md)
predict:
  mode: combined

# the MRU at the hull's centre of gravity with its default accelerometer and gyro (bias, noise,
# 5 ms latency) and a 3rd-order high-pass at 1/(100 s). The default 1/(20 s) leads the heave by
# 35-74 deg at 6-12 s and leaves every controller near 30 % CE; 1/(100 s) leads by 6.9-13.8 deg
# (an error |HP_3 - 1| of 12-24 % of the heave, docs/sensors.md), and its integrators settle
# within the run where 1/(400 s) does not (the PI on Hs 2 m, Tp 8 s from 45 deg, seeds 1..2:
# 30 % at 1/(20 s), 84.5 % at 1/(100 s), 20 +/- 50 % at 1/(400 s))
sensors:
  heave:
    model: mru
    mru:
      filter_corner_period_s: 100
