# link 39 of 40, made by ../make_deep_chain.sh
extends: link_40.yaml
