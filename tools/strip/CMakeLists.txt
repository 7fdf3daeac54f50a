target_sources(shadekit_core PRIVATE ast_reach.cpp strip.cpp text_items.cpp)
