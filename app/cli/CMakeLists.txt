# nereid-cli: the command line of spec section 7. The commands live in a library so tests can
# call them in-process as well as through the executable.
add_library(nereid_cli_commands STATIC
    clicommands.h clicommands.cpp
    framerange.h framerange.cpp
    swimcommand.cpp
)
target_link_libraries(nereid_cli_commands PUBLIC nereid_options nereid_model)
if(TARGET nereid_skin AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/skincommand.cpp)
    target_sources(nereid_cli_commands PRIVATE skincommand.cpp)
    target_link_libraries(nereid_cli_commands PUBLIC nereid_skin)
    target_compile_definitions(nereid_cli_commands PUBLIC NEREID_HAVE_SKIN)
endif()

# `render` draws with the viewport's renderer, when the views are built.
if(TARGET nereid_views)
    target_sources(nereid_cli_commands PRIVATE rendercommand.h rendercommand.cpp)
    target_link_libraries(nereid_cli_commands PUBLIC nereid_views Qt6::OpenGL)
    target_compile_definitions(nereid_cli_commands PUBLIC NEREID_HAVE_RENDER)
endif()

add_executable(nereid-cli main.cpp)
target_link_libraries(nereid-cli PRIVATE nereid_cli_commands)
nereid_add_resources(nereid-cli)
