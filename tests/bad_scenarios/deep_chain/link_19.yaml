# link 19 of 40, made by ../make_deep_chain.sh
extends: link_20.yaml
