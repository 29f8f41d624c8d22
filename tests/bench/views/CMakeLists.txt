# Viewport benchmark (Google Benchmark): frame time of the ball renderer with 10 000 balls drawn
# into an offscreen framebuffer. Needs a display with OpenGL 3.3: run it under xvfb-run -a.
find_package(benchmark REQUIRED)
add_executable(bench_viewport bench_viewport.cpp)
target_link_libraries(bench_viewport PRIVATE nereid_options nereid_views nereid_test_support benchmark::benchmark)
target_compile_features(bench_viewport PRIVATE cxx_std_20)
