# One Qt Test executable per topic; every test runs under CTest.
# nereid_add_test(NAME tst_x SOURCES a.cpp LIBS lib... [GUI])
# GUI tests run on the real platform (scripts/test wraps CTest in xvfb-run); the others use the
# offscreen platform so they never need a display.
add_custom_target(nereid_tests)
add_dependencies(nereid_tests nereid-cli)

function(nereid_add_test)
    cmake_parse_arguments(T "GUI" "NAME" "SOURCES;LIBS" ${ARGN})
    add_executable(${T_NAME} ${T_SOURCES})
    target_link_libraries(${T_NAME} PRIVATE nereid_options Qt6::Test ${T_LIBS})
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
    if(NOT T_GUI)
        set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    else()
        # Mesa's drivers and libdbus leak at exit from libraries already unloaded (no symbol to
        # suppress): GUI tests keep address and UB checks but skip the exit-time leak check,
        # which every other test still makes.
        set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT
                             "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
        # One at a time on the display: two GUI tests side by side take the active window from
        # each other, and a shortcut reaches only the active window (tst_animationgui's second
        # Space went to the other test's window while its first played).
        set_tests_properties(${T_NAME} PROPERTIES RESOURCE_LOCK display)
    endif()
    set_tests_properties(${T_NAME} PROPERTIES TIMEOUT 600)
    add_dependencies(nereid_tests ${T_NAME})
endfunction()

add_subdirectory(support)

foreach(dir animation model cli skin editor views app)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
if(NEREID_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
endif()
if(NEREID_BUILD_FUZZERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
    add_subdirectory(fuzz)
endif()
