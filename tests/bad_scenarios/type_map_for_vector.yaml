# vectors are [x, y, z] lists
crane:
  boom_tip_m: {x: 0, y: 12, z: 34}
