# link 34 of 40, made by ../make_deep_chain.sh
extends: link_35.yaml
