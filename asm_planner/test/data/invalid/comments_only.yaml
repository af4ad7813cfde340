# a goal file with nothing but a comment

