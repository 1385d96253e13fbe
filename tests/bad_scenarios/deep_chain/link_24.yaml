# link 24 of 40, made by ../make_deep_chain.sh
extends: link_25.yaml
