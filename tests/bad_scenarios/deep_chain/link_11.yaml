# link 11 of 40, made by ../make_deep_chain.sh
extends: link_12.yaml
