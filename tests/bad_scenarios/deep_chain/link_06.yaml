# link 6 of 40, made by ../make_deep_chain.sh
extends: link_07.yaml
