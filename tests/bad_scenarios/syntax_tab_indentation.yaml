# YAML forbids tabs for indentation
rope:
	length_m: 25
