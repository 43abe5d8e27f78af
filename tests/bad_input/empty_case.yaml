# expect: 1
