# link 37 of 40, made by ../make_deep_chain.sh
extends: link_38.yaml
