# nereid-make-creatures: writes the example reef of resources/creatures (run by hand, see the
# program's header comment).
add_executable(nereid-make-creatures makecreatures.cpp)
target_link_libraries(nereid-make-creatures PRIVATE nereid_options nereid_model)
