# The scenario the README's first run uses: the paper's Case 1.
extends: paper/case1.yaml
