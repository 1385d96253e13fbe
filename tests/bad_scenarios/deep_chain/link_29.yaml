# link 29 of 40, made by ../make_deep_chain.sh
extends: link_30.yaml
