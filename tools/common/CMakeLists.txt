target_sources(shadekit_core PRIVATE diagnostic.cpp source_file.cpp target.cpp line_map.cpp toml_input.cpp
                                     watched_child.cpp)
target_link_libraries(shadekit_core PUBLIC nlohmann_json::nlohmann_json)
