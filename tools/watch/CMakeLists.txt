# The watcher is part of the public API (include/shadekit/watch.h): into libshadekit.so.
target_sources(shadekit_api_objects PRIVATE watcher.cpp)
