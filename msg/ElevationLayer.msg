string name                # mean, variance, count, min, max, filtered, class
float32[] data             # row-major, index = row * width + column, row 0 at the lowest y; NaN = empty
