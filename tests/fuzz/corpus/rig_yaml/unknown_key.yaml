# A misspelt key.
name: bad
components:
  arm:
    backend: mock
  head:
    backend: mock
    time_constnat: 0.1
