# link 27 of 40, made by ../make_deep_chain.sh
extends: link_28.yaml
