# link 13 of 40, made by ../make_deep_chain.sh
extends: link_14.yaml
