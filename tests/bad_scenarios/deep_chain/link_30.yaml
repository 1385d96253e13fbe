# link 30 of 40, made by ../make_deep_chain.sh
extends: link_31.yaml
