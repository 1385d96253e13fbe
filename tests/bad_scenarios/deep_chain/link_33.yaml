# link 33 of 40, made by ../make_deep_chain.sh
extends: link_34.yaml
