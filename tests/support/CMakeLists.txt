# Helpers shared by tests, benchmarks and fuzz targets: seeded random creatures, the built-in
# creatures' paths.
add_library(nereid_test_support STATIC randomcreature.h randomcreature.cpp
            builtincreatures.h builtincreatures.cpp)
target_link_libraries(nereid_test_support PUBLIC nereid_model)
