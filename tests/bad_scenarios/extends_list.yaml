# extends takes one path
extends: [a.yaml, b.yaml]
