# nereid-render: draws frames of a document with the viewport's renderer into PNG files, in an
# offscreen OpenGL context. Apart from nereid-cli so that one stays free of any display.
add_executable(nereid-render main.cpp)
target_link_libraries(nereid-render PRIVATE nereid_options nereid_cli_commands nereid_views
                      Qt6::OpenGL)
nereid_add_resources(nereid-render)
