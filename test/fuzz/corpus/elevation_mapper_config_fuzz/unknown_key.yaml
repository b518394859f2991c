elevation_mapper:
  resolution_m: 0.05
  length_x_m: 2
  length_y_m: 2
  max_stepp_m: 0.05
