# libFuzzer targets, built with clang outside catkin (scripts/fuzz). Each area adds its targets in
# test/fuzz/<area>.cmake with rta_fuzz_target(); seed corpora live in test/fuzz/corpus/<target>/.
cmake_minimum_required(VERSION 3.16)
project(rover_turn_assist_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(RTA_ROOT ${CMAKE_CURRENT_LIST_DIR}/../..)
add_compile_options(-g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_link_options(-fsanitize=fuzzer,address,undefined)
find_package(Eigen3 REQUIRED)

function(rta_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${RTA_ROOT}/include ${EIGEN3_INCLUDE_DIRS} ${ARG_INCLUDES})
  target_compile_definitions(${name} PRIVATE RTA_SOURCE_DIR="${RTA_ROOT}")
  target_link_libraries(${name} ${ARG_LIBS})
endfunction()

file(GLOB RTA_FUZZ_FRAGMENTS ${CMAKE_CURRENT_LIST_DIR}/*.cmake)
foreach(fragment ${RTA_FUZZ_FRAGMENTS})
  include(${fragment})
endforeach()
