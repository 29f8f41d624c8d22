# Google Benchmark programs (Release build): `build/release/tests/bench/bench_model`.
find_package(benchmark REQUIRED)
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE nereid_test_support benchmark::benchmark)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/skin/CMakeLists.txt AND TARGET nereid_skin)
    add_subdirectory(skin)
endif()
