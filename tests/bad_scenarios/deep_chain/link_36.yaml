# link 36 of 40, made by ../make_deep_chain.sh
extends: link_37.yaml
