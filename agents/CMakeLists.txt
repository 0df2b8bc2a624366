add_library(skyherd_agents STATIC caps.cpp sheep_model.cpp observation.cpp)
target_link_libraries(skyherd_agents PUBLIC skyherd_core)
