# The built-in creatures (written by scripts/makecreatures.cpp), compiled into every program
# that calls nereid_add_resources().
set(NEREID_CREATURE_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/creatures/eel.nereid
    ${CMAKE_CURRENT_SOURCE_DIR}/creatures/fish.nereid
    ${CMAKE_CURRENT_SOURCE_DIR}/creatures/jellyfish.nereid
    ${CMAKE_CURRENT_SOURCE_DIR}/creatures/manta.nereid
    ${CMAKE_CURRENT_SOURCE_DIR}/creatures/octopus.nereid
    CACHE INTERNAL "")
function(nereid_add_resources target)
    qt_add_resources(${target} nereid_creatures
        PREFIX /
        BASE ${PROJECT_SOURCE_DIR}/resources
        FILES ${NEREID_CREATURE_FILES})
endfunction()
