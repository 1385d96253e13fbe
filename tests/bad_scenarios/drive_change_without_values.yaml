# a change that changes nothing
drive:
  changes:
    - {at_s: 30}
