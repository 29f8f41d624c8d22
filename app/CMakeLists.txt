add_subdirectory(cli)
if(NEREID_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt)
    add_subdirectory(editor)
endif()
