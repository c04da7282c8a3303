# expect: a case is a mapping
just a string
