nereid_add_test(NAME tst_skinchecks SOURCES tst_skinchecks.cpp creatures.h LIBS nereid_skin)
