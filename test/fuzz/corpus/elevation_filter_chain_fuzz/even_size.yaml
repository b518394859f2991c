elevation_filters:
  - {name: a, type: mean, params: {size: 4}}
