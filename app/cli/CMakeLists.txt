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

add_executable(nereid-cli main.cpp)
target_link_libraries(nereid-cli PRIVATE nereid_cli_commands)
nereid_add_resources(nereid-cli)
