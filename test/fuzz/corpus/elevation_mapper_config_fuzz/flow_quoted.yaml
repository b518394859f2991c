elevation_mapper: {resolution_m: 0.1, length_x_m: 3, length_y_m: 3, unknown_value: 100, max_step_m: "0.05"}
