# link 10 of 40, made by ../make_deep_chain.sh
extends: link_11.yaml
