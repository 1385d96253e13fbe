# nothing like it in physics
physics:
  wobble: 1
