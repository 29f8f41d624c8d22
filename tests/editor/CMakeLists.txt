# Tests of the editing layer (Document, commands, BallTreeModel) and, with the GUI, the editor.
nereid_add_test(NAME tst_document SOURCES tst_document.cpp LIBS nereid_test_support)
nereid_add_test(NAME tst_balltreemodel SOURCES tst_balltreemodel.cpp LIBS nereid_test_support)
if(TARGET nereid_editor)
    nereid_add_test(NAME tst_editorgui SOURCES tst_editorgui.cpp LIBS nereid_editor GUI)
    nereid_add_resources(tst_editorgui)
endif()
