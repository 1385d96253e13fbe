# link 9 of 40, made by ../make_deep_chain.sh
extends: link_10.yaml
