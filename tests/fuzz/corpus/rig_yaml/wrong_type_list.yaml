# A list where one joint name is a map.
name: bad
components:
  arm:
    backend: mock
    joints: [a, {b: 1}]
