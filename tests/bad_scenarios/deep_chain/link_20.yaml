# link 20 of 40, made by ../make_deep_chain.sh
extends: link_21.yaml
