# a number written as a word
duration_s: sixty
