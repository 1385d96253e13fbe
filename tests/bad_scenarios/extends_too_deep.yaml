# a chain of 40 files (deep_chain/, made by make_deep_chain.sh); at most 32 levels
extends: deep_chain/link_01.yaml
