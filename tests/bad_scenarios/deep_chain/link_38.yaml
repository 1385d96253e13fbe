# link 38 of 40, made by ../make_deep_chain.sh
extends: link_39.yaml
