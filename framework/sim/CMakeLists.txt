# The simulator: episodes of a scenario with a pipeline (ARCHITECTURE.md §9).
add_library(hanav_sim STATIC episode.cpp humans.cpp perception.cpp contacts.cpp)
target_link_libraries(hanav_sim PUBLIC hanav_scenario hanav_framework)
