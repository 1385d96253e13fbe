# link 16 of 40, made by ../make_deep_chain.sh
extends: link_17.yaml
