# the closing quote of the name never comes
duration_s: 60
name: "case 1
