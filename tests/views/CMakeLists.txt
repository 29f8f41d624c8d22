# Tests of the viewport's drawing: the screen geometry of the camera and of impostors (no display
# needed) and the renderer itself, drawn into a framebuffer object on the real platform.
if(TARGET nereid_views)
    nereid_add_test(NAME tst_spherescreenbounds SOURCES tst_spherescreenbounds.cpp
                    LIBS nereid_views)
    nereid_add_test(NAME tst_viewcamera SOURCES tst_viewcamera.cpp LIBS nereid_views)
    nereid_add_test(NAME tst_viewportrenderer SOURCES tst_viewportrenderer.cpp
                    LIBS nereid_views nereid_test_support GUI)
endif()
