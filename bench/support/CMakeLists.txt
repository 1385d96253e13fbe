# workloads shared by the benchmarks and the tests that check them (not production code)
add_library(heavesim_closed_loop STATIC closed_loop.cc)
target_include_directories(heavesim_closed_loop PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heavesim_closed_loop PUBLIC heavesim_control)
