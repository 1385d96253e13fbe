# a plain value cannot hold ": "; quote it
name: case: one
