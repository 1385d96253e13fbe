# link 5 of 40, made by ../make_deep_chain.sh
extends: link_06.yaml
