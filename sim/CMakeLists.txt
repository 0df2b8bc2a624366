# The tick (Simulation), its step record and the recorder interface: what
# every way of running skyherd (CLI, batch, tests, Python) drives.
add_library(skyherd_sim STATIC simulation.cpp)
target_link_libraries(skyherd_sim PUBLIC skyherd_controllers skyherd_engine skyherd_scenarios skyherd_agents skyherd_world skyherd_core)
