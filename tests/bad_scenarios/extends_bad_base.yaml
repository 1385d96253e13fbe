# the error is in the base file, and the message names it
extends: base_with_bad_length.yaml
duration_s: 30
