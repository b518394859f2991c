elevation_filters:
  - {name: a, type: median}
  - {name: a, type: mean}
