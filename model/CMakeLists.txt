# nereid_model: the ball graph, kinematics, edits, collisions and the document format.
add_library(nereid_model STATIC
    ball.h ball.cpp
    ballgraph.h ballgraph.cpp
    graphchange.h graphchange.cpp
    pose.h
    poseprogram.h poseprogram.cpp
    kinematics.h kinematics.cpp
    collisionindex.h collisionindex.cpp
    collisions.h collisions.cpp
    scene.h scene.cpp
    edits.h edits.cpp
    swimedit.h swimedit.cpp
    documentdata.h
    jsonnumber.h jsonnumber.cpp
    jsonparser.h jsonparser.cpp
    jsonvalue.h jsonvalue.cpp
    documentio.h documentreader.cpp documentwriter.cpp
)
target_link_libraries(nereid_model PUBLIC nereid_options nereid_animation Qt6::Core Qt6::Gui)

# The editing layer (issue 4): the Document, its undo commands and the outliner's item model.
target_sources(nereid_model PRIVATE
    document.h document.cpp
    balltreemodel.h balltreemodel.cpp
    commands/commandid.h
    commands/applygraphchange.h commands/applygraphchange.cpp
    commands/keyedits.h commands/keyedits.cpp
    commands/channeledits.h commands/channeledits.cpp
)
# Lets the compiler fuse sin/cos pairs into one sincos in the kinematics (nothing here reads errno).
set_source_files_properties(kinematics.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
