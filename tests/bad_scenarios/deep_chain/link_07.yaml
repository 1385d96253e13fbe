# link 7 of 40, made by ../make_deep_chain.sh
extends: link_08.yaml
