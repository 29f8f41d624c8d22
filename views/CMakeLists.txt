# nereid_views: the editor's widgets (viewport, docks); no document logic of their own.
add_library(nereid_views STATIC
    picking.h picking.cpp
    viewcamera.h viewcamera.cpp
    drawingorigin.h
    spherescreenbounds.h spherescreenbounds.cpp
    offscreengl.h offscreengl.cpp
    viewport.h viewport.cpp
    viewportrenderer.h viewportrenderer.cpp
    heapreuse.h heapreuse.cpp
    outlinerdock.h outlinerdock.cpp
    propertiesdock.h propertiesdock.cpp
    historydock.h historydock.cpp
    timeaxis.h timeaxis.cpp
    timelinewidget.h timelinewidget.cpp
    timelinedock.h timelinedock.cpp
    curveeditorwidget.h curveeditorwidget.cpp
    curveeditordock.h curveeditordock.cpp
    collisionsdock.h collisionsdock.cpp
    swimcycledialog.h swimcycledialog.cpp
)
target_link_libraries(nereid_views PUBLIC nereid_options nereid_model Qt6::Widgets Qt6::OpenGL
                      Qt6::OpenGLWidgets)
# The live skin and its export, when the skin library is there.
if(TARGET nereid_skin)
    target_sources(nereid_views PRIVATE
        liveskin.h liveskin.cpp
        skinexporter.h skinexporter.cpp
        skinsnapshot.h skinsnapshot.cpp)
    target_link_libraries(nereid_views PUBLIC nereid_skin)
    target_compile_definitions(nereid_views PUBLIC NEREID_HAVE_SKIN)
endif()
