# link 2 of 40, made by ../make_deep_chain.sh
extends: link_03.yaml
