# link 12 of 40, made by ../make_deep_chain.sh
extends: link_13.yaml
