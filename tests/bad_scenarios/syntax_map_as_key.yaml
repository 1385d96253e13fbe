# a flow map used as a key
{rope: 1}: 25
