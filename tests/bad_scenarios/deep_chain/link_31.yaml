# link 31 of 40, made by ../make_deep_chain.sh
extends: link_32.yaml
