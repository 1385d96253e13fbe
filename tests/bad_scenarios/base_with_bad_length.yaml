# extended by extends_bad_base.yaml
rope:
  length_m: -1
