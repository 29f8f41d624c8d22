# The built-in creatures, compiled into every program that calls nereid_add_resources().
set(NEREID_CREATURE_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/creatures/octopus.nereid
    CACHE INTERNAL "")
function(nereid_add_resources target)
    qt_add_resources(${target} nereid_creatures
        PREFIX /
        BASE ${PROJECT_SOURCE_DIR}/resources
        FILES ${NEREID_CREATURE_FILES})
endfunction()
