nereid_add_test(NAME tst_cli SOURCES tst_cli.cpp LIBS nereid_model)
target_compile_definitions(tst_cli PRIVATE NEREID_CLI="$<TARGET_FILE:nereid-cli>"
                           NEREID_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                           NEREID_CREATURES="${CMAKE_SOURCE_DIR}/resources/creatures")
add_dependencies(tst_cli nereid-cli)

# `render` draws with OpenGL, so its test runs on the real platform (scripts/test uses xvfb-run).
if(TARGET nereid_views)
    nereid_add_test(NAME tst_render SOURCES tst_render.cpp LIBS Qt6::Gui GUI)
    target_compile_definitions(tst_render PRIVATE NEREID_CLI="$<TARGET_FILE:nereid-cli>")
    add_dependencies(tst_render nereid-cli)
endif()
