#pragma once

#include "animation/key.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace nereid {

class BallGraph;

/// The balls of a graph compiled for posing many frames: one fixed-size step per ball in
/// evaluation order, the keys of every animated channel packed into one array in that order,
/// and static channels folded to values. Channels keyed at the same frames (with the same
/// extrapolation) share a key-time track, whose segment search is done once per frame.
/// Built by BallGraph::poseProgram() when the graph changed; run by evaluatePoseInto().
/// Holds slots and numbers only, so a copy of the graph may share it.
struct PoseProgram
{
    /// How one channel's value is made at a frame.
    enum class Source : std::uint8_t {
        Static,     ///< pool[data] is the value
        Constant,   ///< every segment constant: the keys' values at pool[data]
        Linear,     ///< every segment linear
        CatmullRom, ///< every segment catmull-rom: values, then one tangent per key
        Bezier,     ///< every segment bezier: values, then x1, x2, y1, y2 per segment
        Mixed,      ///< values, tangents, Bézier controls, then each segment's interpolation
    };

    /// A sorted list of key frames and an extrapolation mode, shared by channels.
    struct Track
    {
        std::uint32_t frames = 0; ///< offset in trackFrames
        std::uint32_t count = 0;
        Extrapolation extrapolation = Extrapolation::Constant;
    };

    /// One ball. channels[0] is the radius; then the DOFs of the kind: Ball0 translation x, y,
    /// z; Ball1 theta1, theta2; Ball2 phi.
    struct Step
    {
        std::array<Source, 4> sources{};
        std::uint8_t kind = 0;
        std::int8_t side = 1;
        std::int32_t slot = 0;
        std::array<std::int32_t, 3> parents{-1, -1, -1};
        std::int32_t rootAxes = -1; ///< Ball0: index in rootAxes; -1 when the rotation is animated
        std::array<std::uint32_t, 4> tracks{};
        std::array<std::uint32_t, 4> data{}; ///< offsets in pool
    };

    std::vector<Step> steps;
    std::vector<Track> tracks;
    std::vector<double> trackFrames;
    std::vector<double> pool;
    std::vector<Eigen::Matrix3d> rootAxes; ///< the static rotations of roots, as matrices
};

/// Compiles \a graph (see PoseProgram).
PoseProgram buildPoseProgram(const BallGraph &graph);

} // namespace nereid
