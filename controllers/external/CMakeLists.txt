# The navigators of a user's controller (external_navigators.hpp): plugins
# through dlopen, and the host side of the Python one. No libpython here:
# python/ builds the bridge module this library loads on demand.
add_library(skyherd_external_navigators STATIC plugin_navigator.cpp python_host.cpp)
target_link_libraries(skyherd_external_navigators PUBLIC skyherd_core skyherd_plugin_api PRIVATE ${CMAKE_DL_LIBS})
