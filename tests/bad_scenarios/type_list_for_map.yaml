# rope is a map of keys, not a list of values
rope: [25, 0.2]
