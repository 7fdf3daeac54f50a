target_sources(shadekit_core PRIVATE reflect.cpp reflection_json.cpp std140.cpp)
