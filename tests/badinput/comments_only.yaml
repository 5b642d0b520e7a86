# a scenario file with nothing in it
# (only comments)
