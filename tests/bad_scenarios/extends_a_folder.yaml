# extends names a folder
extends: deep_chain
