# a bare number as the whole document
# expect: 3: expected a mapping
42
