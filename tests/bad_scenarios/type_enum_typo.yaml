# a misspelt choice
hull:
  forces: presure
