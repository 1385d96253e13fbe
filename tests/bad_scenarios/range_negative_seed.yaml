# seeds are unsigned
seed: -1
