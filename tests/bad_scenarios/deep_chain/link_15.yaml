# link 15 of 40, made by ../make_deep_chain.sh
extends: link_16.yaml
