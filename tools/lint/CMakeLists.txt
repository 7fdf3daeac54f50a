target_sources(shadekit_core PRIVATE rules.cpp value_range.cpp value_refine.cpp ast_numeric.cpp ast_portability.cpp ast_es100.cpp
                                     ast_usage.cpp rules_text.cpp source_scan.cpp suppress.cpp
                                     output.cpp driver.cpp)
