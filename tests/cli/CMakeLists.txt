nereid_add_test(NAME tst_cli SOURCES tst_cli.cpp LIBS nereid_model)
target_compile_definitions(tst_cli PRIVATE NEREID_CLI="$<TARGET_FILE:nereid-cli>"
                           NEREID_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
add_dependencies(tst_cli nereid-cli)
# nereid-render draws with OpenGL, so it runs on the real platform (scripts/test uses xvfb-run).
if(TARGET nereid-render)
    add_test(NAME render_frames
             COMMAND nereid-render :/creatures/fish.nereid --frames 0:1 --size 64x48
                     -o ${CMAKE_CURRENT_BINARY_DIR}/render_frame_%04d.png)
    set_tests_properties(render_frames PROPERTIES PASS_REGULAR_EXPRESSION "render_frame_0001.png"
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
    add_dependencies(nereid_tests nereid-render)
endif()
