outer:
  inner: 1
  list:
    - {x: 1, x: 2}
