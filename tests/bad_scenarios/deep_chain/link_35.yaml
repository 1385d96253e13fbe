# link 35 of 40, made by ../make_deep_chain.sh
extends: link_36.yaml
