# booleans are true or false (YAML 1.2), not yes/no
physics:
  fixed_hull: yes
