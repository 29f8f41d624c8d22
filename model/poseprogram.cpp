#include "model/poseprogram.h"

#include "animation/curvemath.h"
#include "model/ballgraph.h"

#include <Eigen/Geometry>

#include <bit>
#include <cstring>
#include <unordered_map>

namespace nereid {

namespace {

class Builder
{
public:
    explicit Builder(PoseProgram &program)
        : m_program(program)
    {}

    /// Appends a channel's data to the pool; returns its source and writes its offset and track.
    PoseProgram::Source add(const Channel &channel, std::uint32_t *data, std::uint32_t *track)
    {
        std::vector<double> &pool = m_program.pool;
        *data = static_cast<std::uint32_t>(pool.size());
        const std::vector<Key> &keys = channel.keys();
        if (keys.empty()) {
            pool.push_back(channel.staticValue());
            *track = 0;
            return PoseProgram::Source::Static;
        }
        *track = trackOf(keys, channel.extrapolation());

        const std::size_t n = keys.size();
        bool uniform = true;
        bool anyCatmullRom = false;
        bool anyBezier = false;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            uniform = uniform && keys[i].interp == keys[0].interp;
            anyCatmullRom = anyCatmullRom || keys[i].interp == Interpolation::CatmullRom;
            anyBezier = anyBezier || keys[i].interp == Interpolation::Bezier;
        }
        PoseProgram::Source source = PoseProgram::Source::Constant;
        if (n < 2)
            source = PoseProgram::Source::Constant;
        else if (!uniform)
            source = PoseProgram::Source::Mixed;
        else
            source = sourceOf(keys[0].interp);
        if (source == PoseProgram::Source::Mixed)
            anyCatmullRom = anyBezier = true;

        for (const Key &key : keys)
            pool.push_back(key.value);
        if (anyCatmullRom) {
            for (std::size_t k = 0; k < n; ++k) {
                const Key &prev = keys[k == 0 ? 0 : k - 1];
                const Key &next = keys[k + 1 == n ? k : k + 1];
                pool.push_back(catmullRomTangent(prev.frame, prev.value, next.frame, next.value));
            }
        }
        if (anyBezier) {
            for (std::size_t i = 0; i + 1 < n; ++i) {
                const Key &a = keys[i];
                const Key &b = keys[i + 1];
                const double gap = b.frame - a.frame;
                Eigen::Vector2d right = a.right;
                Eigen::Vector2d left = b.left;
                Channel::clampSegmentHandles(gap, right, left);
                pool.push_back(right.x());
                pool.push_back(gap + left.x());
                pool.push_back(a.value + right.y());
                pool.push_back(b.value + left.y());
            }
        }
        if (source == PoseProgram::Source::Mixed) {
            for (std::size_t i = 0; i + 1 < n; ++i)
                pool.push_back(static_cast<double>(keys[i].interp));
        }
        return source;
    }

private:
    static PoseProgram::Source sourceOf(Interpolation interp)
    {
        switch (interp) {
        case Interpolation::Constant:
            return PoseProgram::Source::Constant;
        case Interpolation::Linear:
            return PoseProgram::Source::Linear;
        case Interpolation::CatmullRom:
            return PoseProgram::Source::CatmullRom;
        case Interpolation::Bezier:
            return PoseProgram::Source::Bezier;
        }
        return PoseProgram::Source::Mixed;
    }

    /// The track of these key frames, shared with earlier channels keyed at the same frames.
    std::uint32_t trackOf(const std::vector<Key> &keys, Extrapolation extrapolation)
    {
        std::uint64_t hash = 1469598103934665603ull ^ static_cast<std::uint64_t>(extrapolation);
        for (const Key &key : keys)
            hash = (hash ^ std::bit_cast<std::uint64_t>(key.frame)) * 1099511628211ull;
        hash ^= keys.size();

        std::vector<double> &frames = m_program.trackFrames;
        const auto it = m_trackOfHash.find(hash);
        if (it != m_trackOfHash.end()) {
            const PoseProgram::Track &track = m_program.tracks[it->second];
            bool same = track.count == keys.size() && track.extrapolation == extrapolation;
            for (std::size_t k = 0; same && k < keys.size(); ++k)
                same = std::bit_cast<std::uint64_t>(frames[track.frames + k])
                       == std::bit_cast<std::uint64_t>(keys[k].frame);
            if (same)
                return it->second;
        }
        PoseProgram::Track track;
        track.frames = static_cast<std::uint32_t>(frames.size());
        track.count = static_cast<std::uint32_t>(keys.size());
        track.extrapolation = extrapolation;
        for (const Key &key : keys)
            frames.push_back(key.frame);
        const auto index = static_cast<std::uint32_t>(m_program.tracks.size());
        m_program.tracks.push_back(track);
        // On a hash collision with different frames the newer track simply is not shared.
        m_trackOfHash.emplace(hash, index);
        return index;
    }

    PoseProgram &m_program;
    std::unordered_map<std::uint64_t, std::uint32_t> m_trackOfHash;
};

} // namespace

PoseProgram buildPoseProgram(const BallGraph &graph)
{
    PoseProgram program;
    const std::vector<int> &order = graph.evaluationOrder();
    program.steps.reserve(order.size());
    // An upper bound of the pool (at most 7 numbers a key), so it never grows by copying.
    std::size_t poolBound = 0;
    for (int slot : order) {
        const Ball &ball = graph.atSlot(slot);
        for (const Channel *channel : {&ball.radius,
                                       &ball.translation[0],
                                       &ball.translation[1],
                                       &ball.translation[2],
                                       &ball.theta1,
                                       &ball.theta2,
                                       &ball.phi})
            poolBound += 1 + 7 * channel->keys().size();
    }
    program.pool.reserve(poolBound);
    Builder builder(program);
    for (int slot : order) {
        const Ball &ball = graph.atSlot(slot);
        PoseProgram::Step step;
        step.slot = slot;
        step.kind = static_cast<std::uint8_t>(ball.kind());
        step.side = static_cast<std::int8_t>(ball.side >= 0 ? 1 : -1);
        step.parents = graph.parentSlots(slot);
        std::array<const Channel *, 4> channels{&ball.radius, nullptr, nullptr, nullptr};
        switch (ball.kind()) {
        case BallKind::Ball0:
            channels
                = {&ball.radius, &ball.translation[0], &ball.translation[1], &ball.translation[2]};
            if (!ball.rotation.isAnimated()) {
                step.rootAxes = static_cast<std::int32_t>(program.rootAxes.size());
                program.rootAxes.push_back(
                    ball.rotation.staticValue().normalized().toRotationMatrix());
            }
            break;
        case BallKind::Ball1:
            channels[1] = &ball.theta1;
            channels[2] = &ball.theta2;
            break;
        case BallKind::Ball2:
            channels[1] = &ball.phi;
            break;
        case BallKind::Ball3:
            break;
        }
        for (std::size_t c = 0; c < channels.size(); ++c) {
            if (channels[c])
                step.sources[c] = builder.add(*channels[c], &step.data[c], &step.tracks[c]);
        }
        program.steps.push_back(step);
    }
    return program;
}

} // namespace nereid
