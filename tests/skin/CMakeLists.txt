nereid_add_test(NAME tst_skinchecks SOURCES tst_skinchecks.cpp creatures.h LIBS nereid_skin)
nereid_add_test(NAME tst_skinproperties SOURCES tst_skinproperties.cpp creatures.h skindistance.h
                testmeshes.h LIBS nereid_skin)
nereid_add_test(NAME tst_meshverify SOURCES tst_meshverify.cpp creatures.h LIBS nereid_skin)
nereid_add_test(NAME tst_slivercollapse SOURCES tst_slivercollapse.cpp LIBS nereid_skin)
nereid_add_test(NAME tst_coveredvertices SOURCES tst_coveredvertices.cpp testmeshes.h LIBS nereid_skin)
nereid_add_test(NAME tst_holeclosing SOURCES tst_holeclosing.cpp testmeshes.h LIBS nereid_skin)
nereid_add_test(NAME tst_pinchsplit SOURCES tst_pinchsplit.cpp testmeshes.h LIBS nereid_skin)
nereid_add_test(NAME tst_trimeshbuild SOURCES tst_trimeshbuild.cpp testmeshes.h creatures.h LIBS nereid_skin)
nereid_add_test(NAME tst_solidvolume SOURCES tst_solidvolume.cpp creatures.h LIBS nereid_skin)
nereid_add_test(NAME tst_skinindexes SOURCES tst_skinindexes.cpp creatures.h LIBS nereid_skin)
nereid_add_test(NAME tst_skinscheduler SOURCES tst_skinscheduler.cpp creatures.h LIBS nereid_skin)
nereid_add_test(NAME tst_exampleskins SOURCES tst_exampleskins.cpp skindistance.h LIBS nereid_skin
                nereid_test_support)
nereid_add_resources(tst_exampleskins)
# Both build a few hundred skins in one test function: more than QtTest's default 5 minutes on a
# loaded machine or under sanitizers.
set_property(TEST tst_skinproperties tst_exampleskins APPEND PROPERTY ENVIRONMENT
             "QTEST_FUNCTION_TIMEOUT=1800000")

# Until tests/bench/CMakeLists.txt exists (it will add_subdirectory(skin) itself), build the skin
# benchmarks from here so they are never orphaned.
if(NEREID_BUILD_BENCHMARKS AND NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../bench/CMakeLists.txt)
    add_subdirectory(../bench/skin ${CMAKE_BINARY_DIR}/tests/bench/skin)
endif()
