# link 21 of 40, made by ../make_deep_chain.sh
extends: link_22.yaml
