# The top level is a plain string.
just some text
