# Default elevation filter chain (elevation_mapper_node ~elevation_filters, elevation_map_tool).
# Each entry: {name: unique, type: registered filter type, params: {...}}; see docs/elevation.md.
# Order: drop pulses, correct uncertain cells, fill small holes and the gaps between the sweep's
# scan lines, then the thesis' edge-preserving variance-weighted convolution.
elevation_filters:
  - {name: spikes, type: spike_median_5x5, params: {ratio: 0.5, min_spike_m: 0.03}}
  - {name: cas, type: certainty, params: {min_count: 3, ratio: 0.5, min_deviation_m: 0.05}}
  - {name: holes, type: fill_holes, params: {max_hole_area_m2: 0.0025}}
  - {name: along_lines, type: fill_gaps, params: {max_gap_m: 0.04}}
  - {name: gaps, type: fill_gaps, params: {max_gap_m: 0.15}}
  - {name: smooth, type: weighted_convolution, params: {variance_layer: variance, min_variance_m2: 1.0e-4}}
