# link 26 of 40, made by ../make_deep_chain.sh
extends: link_27.yaml
