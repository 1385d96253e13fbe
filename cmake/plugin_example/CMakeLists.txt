# A winch plugin built against an installed HeaveSim (docs/install.md):
#   cmake -S /usr/share/heavesim/examples/plugin -B build-plugin && cmake --build build-plugin
#   heavesim run SCENARIO --set control.plugin=build-plugin/ideal_winch.so
cmake_minimum_required(VERSION 3.16)
project(ideal_winch_plugin LANGUAGES C)
find_package(HeaveSim 0.1 REQUIRED)
add_library(ideal_winch MODULE ideal_winch.c)
target_link_libraries(ideal_winch PRIVATE HeaveSim::plugin_abi m)
set_target_properties(ideal_winch PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden)
