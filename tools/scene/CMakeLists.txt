target_sources(shadekit_core PRIVATE scene.cpp plan.cpp variant_choice.cpp report.cpp scene_build.cpp reflect.cpp)
