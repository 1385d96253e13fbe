# link 17 of 40, made by ../make_deep_chain.sh
extends: link_18.yaml
