float64 length_m                # total path length [m]
uint32 cusps                    # number of direction changes
float64 max_curvature_1pm       # largest |curvature| along the path [1/m]
float64 min_clearance_m         # smallest distance from the footprint to an obstacle [m]
float64 planning_time_s         # wall time spent planning [s]
float64 duration_s              # driving time at the customiser's maneuver_speed_mps [s]
