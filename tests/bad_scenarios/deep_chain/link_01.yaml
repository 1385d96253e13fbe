# link 1 of 40, made by ../make_deep_chain.sh
extends: link_02.yaml
