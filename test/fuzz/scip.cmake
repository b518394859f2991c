# scip: the SCIP device, framer and parsers on arbitrary sensor bytes; the emulator on arbitrary
# host commands.
rta_fuzz_target(scip_device_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/scip_device_fuzz.cpp
          ${RTA_ROOT}/src/scip/codec.cpp ${RTA_ROOT}/src/scip/line_framer.cpp ${RTA_ROOT}/src/scip/types.cpp
          ${RTA_ROOT}/src/scip/clock_offset.cpp ${RTA_ROOT}/src/scip/device.cpp ${RTA_ROOT}/src/sim/urg_emulator.cpp)
