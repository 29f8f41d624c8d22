# Skin benchmarks (Google Benchmark) and a diagnostic probe.
find_package(benchmark REQUIRED)

add_executable(bench_skin bench_skin.cpp ../../skin/creatures.h)
target_link_libraries(bench_skin PRIVATE nereid_options nereid_skin nereid_views benchmark::benchmark)
nereid_add_resources(bench_skin) # the built-in creatures

add_executable(skinprobe skinprobe.cpp)
target_link_libraries(skinprobe PRIVATE nereid_options nereid_skin nereid_views)
