# The elevation filters, one file per filter type in src/elevation/filters/ (the registry, the
# chain and the shared row loops beside them); compiled into the elevation core library
# (cmake/elevation.cmake) and into the fuzz targets (test/fuzz/elevation.cmake).
set(RTA_ELEVATION_FILTER_SOURCES)
foreach(file chain registry filter_ops separable mean median convolution weighted_convolution spike_median_5x5
             certainty fill_holes gap_fill)
  list(APPEND RTA_ELEVATION_FILTER_SOURCES ${CMAKE_CURRENT_LIST_DIR}/../src/elevation/filters/${file}.cpp)
endforeach()
