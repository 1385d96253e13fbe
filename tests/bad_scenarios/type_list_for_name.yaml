# the name is one string
name: [case, one]
