# link 3 of 40, made by ../make_deep_chain.sh
extends: link_04.yaml
