# link 25 of 40, made by ../make_deep_chain.sh
extends: link_26.yaml
