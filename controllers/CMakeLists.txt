add_library(skyherd_controllers STATIC
  idle_navigator.cpp strombom_navigator.cpp navigator_factory.cpp
  dbscan.cpp target_selection.cpp)
target_link_libraries(skyherd_controllers PUBLIC skyherd_agents)
