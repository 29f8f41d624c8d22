nereid_add_test(NAME tst_channel SOURCES tst_channel.cpp LIBS nereid_animation)
nereid_add_test(NAME tst_quatchannel SOURCES tst_quatchannel.cpp LIBS nereid_animation)
