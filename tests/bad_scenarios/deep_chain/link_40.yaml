# link 40 of 40, the end of the chain, made by ../make_deep_chain.sh
duration_s: 10
