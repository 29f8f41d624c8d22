#include "model/commands/channeledits.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace nereid {

namespace {

constexpr double kFrameTolerance = 1e-9;

bool inFrames(const std::set<double> &frames, double frame)
{
    const auto it = frames.lower_bound(frame - kFrameTolerance);
    return it != frames.end() && std::abs(*it - frame) <= kFrameTolerance;
}

// Applies \a function to every scalar channel and the rotation of \a ball.
template<typename Scalar, typename Rotation>
void forEachChannel(Ball &ball, Scalar scalar, Rotation rotation)
{
    for (Dof dof : channelDofs(ball.kind())) {
        if (dof == Dof::Rotation)
            rotation(ball.rotation);
        else
            scalar(*ball.channel(dof));
    }
}

// Generic retiming of a key list: keys whose frame is in \a frames move by \a delta. False when
// a moved key would meet another key.
template<typename KeyT>
bool retimed(std::vector<KeyT> &keys, const std::set<double> &frames, double delta)
{
    bool any = false;
    for (KeyT &key : keys) {
        if (inFrames(frames, key.frame)) {
            key.frame += delta;
            any = true;
        }
    }
    if (!any)
        return true;
    std::stable_sort(
        keys.begin(), keys.end(), [](const KeyT &a, const KeyT &b) { return a.frame < b.frame; });
    for (std::size_t i = 1; i < keys.size(); ++i)
        if (keys[i].frame - keys[i - 1].frame <= kFrameTolerance)
            return false;
    return true;
}

} // namespace

std::vector<Dof> channelDofs(BallKind kind)
{
    switch (kind) {
    case BallKind::Ball0:
        return {
            Dof::TranslationX, Dof::TranslationY, Dof::TranslationZ, Dof::Rotation, Dof::Radius};
    case BallKind::Ball1:
        return {Dof::Theta1, Dof::Theta2, Dof::Radius};
    case BallKind::Ball2:
        return {Dof::Phi, Dof::Radius};
    case BallKind::Ball3:
        return {Dof::Radius};
    }
    return {};
}

const Channel *findChannel(const BallGraph &graph, const ChannelRef &ref)
{
    const Ball *ball = graph.find(ref.ballId);
    if (!ball || ref.dof == Dof::Rotation || !dofBelongsTo(ref.dof, ball->kind()))
        return nullptr;
    return ball->channel(ref.dof);
}

std::vector<double> keyFramesOf(const BallGraph &graph, const std::vector<int> &ids)
{
    std::vector<double> frames;
    for (int id : ids) {
        const Ball *ball = graph.find(id);
        if (!ball)
            continue;
        Ball copy = *ball;
        forEachChannel(
            copy,
            [&](const Channel &c) {
                for (const Key &k : c.keys())
                    frames.push_back(k.frame);
            },
            [&](const QuatChannel &c) {
                for (const QuatChannel::Key &k : c.keys())
                    frames.push_back(k.frame);
            });
    }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(),
                             frames.end(),
                             [](double a, double b) { return std::abs(a - b) <= kFrameTolerance; }),
                 frames.end());
    return frames;
}

EditResult replaceChannels(const Scene &scene,
                           const std::vector<std::pair<ChannelRef, Channel>> &channels)
{
    std::map<int, Ball> changed;
    for (const auto &[ref, channel] : channels) {
        const Ball *ball = scene.graph().find(ref.ballId);
        if (!ball)
            return EditResult::refused(QStringLiteral("no ball has id %1").arg(ref.ballId));
        if (ref.dof == Dof::Rotation || !dofBelongsTo(ref.dof, ball->kind()))
            return EditResult::refused(
                QStringLiteral("ball %1 has no scalar %2").arg(ref.ballId).arg(dofName(ref.dof)));
        if (ref.dof == Dof::Radius) {
            const bool positive = channel.isAnimated()
                                      ? std::all_of(channel.keys().begin(),
                                                    channel.keys().end(),
                                                    [](const Key &k) { return k.value > 0; })
                                      : channel.staticValue() > 0;
            if (!positive)
                return EditResult::refused(QStringLiteral("a radius must be greater than 0"));
        }
        auto it = changed.try_emplace(ref.ballId, *ball).first;
        *it->second.channel(ref.dof) = channel;
    }
    EditResult result;
    for (const auto &[id, after] : changed) {
        const Ball &before = *scene.graph().find(id);
        if (!(before == after))
            result.change.replace(before, after);
    }
    return result;
}

EditResult retimeKeys(const Scene &scene,
                      const std::vector<int> &ids,
                      const std::set<double> &frames,
                      double delta)
{
    EditResult result;
    if (delta == 0 || frames.empty())
        return result;
    for (int id : ids) {
        const Ball *ball = scene.graph().find(id);
        if (!ball)
            continue;
        Ball changed = *ball;
        bool ok = true;
        forEachChannel(
            changed,
            [&](Channel &c) {
                std::vector<Key> keys = c.keys();
                if (!retimed(keys, frames, delta))
                    ok = false;
                else if (keys != c.keys())
                    c.setKeys(std::move(keys));
            },
            [&](QuatChannel &c) {
                std::vector<QuatChannel::Key> keys = c.keys();
                if (!retimed(keys, frames, delta))
                    ok = false;
                else if (!(keys == c.keys()))
                    c.setKeys(std::move(keys));
            });
        if (!ok)
            return EditResult::refused(
                QStringLiteral("ball %1 already has a key where a moved key would go").arg(id));
        if (!(changed == *ball))
            result.change.replace(*ball, changed);
    }
    return result;
}

EditResult deleteKeysAt(const Scene &scene,
                        const std::vector<int> &ids,
                        const std::set<double> &frames)
{
    EditResult result;
    for (int id : ids) {
        const Ball *ball = scene.graph().find(id);
        if (!ball)
            continue;
        Ball changed = *ball;
        forEachChannel(
            changed,
            [&](Channel &c) {
                for (int i = static_cast<int>(c.keys().size()) - 1; i >= 0; --i)
                    if (inFrames(frames, c.keys()[i].frame))
                        c.removeKey(i);
            },
            [&](QuatChannel &c) {
                for (int i = static_cast<int>(c.keys().size()) - 1; i >= 0; --i)
                    if (inFrames(frames, c.keys()[i].frame))
                        c.removeKey(i);
            });
        if (!(changed == *ball))
            result.change.replace(*ball, changed);
    }
    return result;
}

EditResult setExtrapolation(const Scene &scene,
                            const std::vector<ChannelRef> &channels,
                            Extrapolation extrapolation)
{
    std::map<int, Ball> changed;
    for (const ChannelRef &ref : channels) {
        const Ball *ball = scene.graph().find(ref.ballId);
        if (!ball || !dofBelongsTo(ref.dof, ball->kind()))
            continue;
        Ball &after = changed.try_emplace(ref.ballId, *ball).first->second;
        if (ref.dof == Dof::Rotation)
            after.rotation.setExtrapolation(extrapolation);
        else
            after.channel(ref.dof)->setExtrapolation(extrapolation);
    }
    EditResult result;
    for (const auto &[id, after] : changed) {
        const Ball &before = *scene.graph().find(id);
        if (!(before == after))
            result.change.replace(before, after);
    }
    return result;
}

} // namespace nereid
