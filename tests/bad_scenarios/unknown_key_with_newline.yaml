# a quoted key with a newline: the message stays on one line
"rope\nlength_m": 20
