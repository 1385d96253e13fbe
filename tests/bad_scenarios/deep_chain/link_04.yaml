# link 4 of 40, made by ../make_deep_chain.sh
extends: link_05.yaml
