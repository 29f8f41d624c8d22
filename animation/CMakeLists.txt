# Keyframed channels: scalar and quaternion curves, interpolation, handles, extrapolation.
add_library(nereid_animation STATIC
    channel.cpp
    channel.h
    curvemath.h
    key.cpp
    key.h
    keylist.h
    quatchannel.cpp
    quatchannel.h
    swimcycle.cpp
    swimcycle.h
)
target_link_libraries(nereid_animation PUBLIC Eigen3::Eigen nereid_options)
