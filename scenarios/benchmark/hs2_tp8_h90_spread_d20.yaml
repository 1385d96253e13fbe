# Sea state B (hs2_tp8_h90_spread_d0.yaml) measured 20 ms late: a transport delay of every channel
# (sensors.delay_s, e.g. a fieldbus and the MRU's serial line) on top of the MRU's own 5 ms;
# every controller's preview is shifted by the sum (predict.latency_s, docs/sensors.md).
extends: hs2_tp8_h90_spread_d0.yaml
sensors:
  delay_s: 0.02
