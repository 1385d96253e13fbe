# link 8 of 40, made by ../make_deep_chain.sh
extends: link_09.yaml
