# link 28 of 40, made by ../make_deep_chain.sh
extends: link_29.yaml
