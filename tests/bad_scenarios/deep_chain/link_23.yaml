# link 23 of 40, made by ../make_deep_chain.sh
extends: link_24.yaml
