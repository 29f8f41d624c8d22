nereid_add_test(NAME tst_cli SOURCES tst_cli.cpp LIBS nereid_model)
target_compile_definitions(tst_cli PRIVATE NEREID_CLI="$<TARGET_FILE:nereid-cli>"
                           NEREID_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
add_dependencies(tst_cli nereid-cli)
