# speed_mps belongs under rope
speed_mps: 0.2
