# link 22 of 40, made by ../make_deep_chain.sh
extends: link_23.yaml
