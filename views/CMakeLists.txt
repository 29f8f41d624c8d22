# nereid_views: the editor's widgets (viewport, docks); no document logic of their own.
add_library(nereid_views STATIC
    picking.h picking.cpp
    viewport.h viewport.cpp
    outlinerdock.h outlinerdock.cpp
    propertiesdock.h propertiesdock.cpp
    historydock.h historydock.cpp
)
target_link_libraries(nereid_views PUBLIC nereid_options nereid_model Qt6::Widgets Qt6::OpenGL
                      Qt6::OpenGLWidgets)
