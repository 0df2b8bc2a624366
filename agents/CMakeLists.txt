add_library(skyherd_agents STATIC
  caps.cpp sheep_behaviour.cpp sheep_model.cpp strombom_sheep.cpp observation.cpp)
target_link_libraries(skyherd_agents PUBLIC skyherd_core)
