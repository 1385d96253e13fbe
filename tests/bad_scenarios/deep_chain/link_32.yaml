# link 32 of 40, made by ../make_deep_chain.sh
extends: link_33.yaml
