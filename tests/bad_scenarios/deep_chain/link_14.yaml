# link 14 of 40, made by ../make_deep_chain.sh
extends: link_15.yaml
