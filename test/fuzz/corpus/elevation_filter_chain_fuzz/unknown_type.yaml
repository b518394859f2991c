elevation_filters:
  - {name: a, type: gaussian, params: {size: 3}}
