# nereid: the editor. MainWindow lives in a library so the GUI tests can drive a real window.
add_library(nereid_editor STATIC mainwindow.h mainwindow.cpp mainwindowanimation.cpp
            mainwindowskin.cpp)
target_link_libraries(nereid_editor PUBLIC nereid_options nereid_views)

add_executable(nereid main.cpp)
target_link_libraries(nereid PRIVATE nereid_editor)
nereid_add_resources(nereid)
