# link 18 of 40, made by ../make_deep_chain.sh
extends: link_19.yaml
