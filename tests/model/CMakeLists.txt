nereid_add_test(NAME tst_kinematics SOURCES tst_kinematics.cpp LIBS nereid_test_support)
nereid_add_test(NAME tst_documentio SOURCES tst_documentio.cpp LIBS nereid_test_support)
nereid_add_test(NAME tst_edits SOURCES tst_edits.cpp LIBS nereid_test_support)
nereid_add_test(NAME tst_collisions SOURCES tst_collisions.cpp LIBS nereid_test_support)
qt_add_resources(tst_kinematics spec_example PREFIX / BASE ${CMAKE_SOURCE_DIR}/tests/data
                 FILES ${CMAKE_SOURCE_DIR}/tests/data/spec-example.nereid)
nereid_add_resources(tst_documentio)
nereid_add_resources(tst_edits)
