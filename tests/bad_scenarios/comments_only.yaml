# a file of comments only
# is an empty scenario
