#include "model/swimedit.h"

#include "model/collisions.h"
#include "model/kinematics.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace nereid {

std::vector<int> swimChainBalls(const BallGraph &graph, int id)
{
    std::vector<int> balls;
    const Ball *ball = graph.find(id);
    if (!ball)
        return balls;
    if (ball->kind() == BallKind::Ball1)
        balls.push_back(id);
    for (int current = id;;) {
        const std::vector<int> children = graph.children(current);
        const auto next = std::find_if(children.begin(), children.end(), [&](int child) {
            return graph.find(child)->kind() == BallKind::Ball1;
        });
        if (next == children.end())
            break;
        balls.push_back(*next);
        current = *next;
    }
    return balls;
}

SwimChain swimChainGeometry(const BallGraph &graph,
                            const std::vector<int> &balls,
                            double *bodyLength)
{
    SwimChain chain;
    if (balls.empty())
        return chain;
    std::vector<double> starts;
    double length = 0;
    for (int id : balls) {
        const Ball &ball = *graph.find(id);
        const double segment
            = graph.find(ball.primaryParent())->radius.evaluate(0) + ball.radius.evaluate(0);
        starts.push_back(length);
        chain.segmentLengths.push_back(segment);
        length += segment;
    }
    length += graph.find(balls.back())->radius.evaluate(0);
    for (double &segment : chain.segmentLengths)
        segment /= length;
    for (double s : starts)
        chain.jointPositions.push_back(s / length);
    if (bodyLength)
        *bodyLength = length;
    return chain;
}

EditResult generateSwimCycle(const Scene &scene, int id, const SwimParameters &params, Dof dof)
{
    const BallGraph &graph = scene.graph();
    if (!graph.contains(id))
        return EditResult::refused(QStringLiteral("no ball has id %1").arg(id));
    if (dof != Dof::Theta1 && dof != Dof::Theta2)
        return EditResult::refused(QStringLiteral("a swim cycle bends theta1 or theta2"));
    if (!(params.period > 0) || !std::isfinite(params.period))
        return EditResult::refused(
            QStringLiteral("the period must be a positive number of frames"));
    if (!(params.tailAmplitude > 0) || !std::isfinite(params.tailAmplitude))
        return EditResult::refused(QStringLiteral("the tail amplitude must be positive"));
    const std::vector<int> balls = swimChainBalls(graph, id);
    if (balls.empty())
        return EditResult::refused(
            QStringLiteral("ball %1 has no chain of one-parent balls to bend").arg(id));
    const SwimChain chain = swimChainGeometry(graph, balls);
    std::vector<double> rest;
    for (int b : balls)
        rest.push_back(graph.find(b)->channel(dof)->evaluate(params.startFrame));
    const std::vector<Channel> channels = swimCycleChannels(chain, params, rest);

    EditResult result;
    for (std::size_t i = 0; i < balls.size(); ++i) {
        const Ball &before = *graph.find(balls[i]);
        Ball after = before;
        *after.channel(dof) = channels[i];
        result.change.replace(before, after);
    }

    // Every whole frame of one period must be free of new collisions.
    BallGraph edited = graph;
    edited.apply(result.change);
    const int frames = int(std::ceil(params.period));
    for (int k = 0; k <= frames; ++k) {
        const double frame = params.startFrame + k;
        const auto now = collidingPairs(edited, evaluatePose(edited, frame));
        if (now.empty())
            continue;
        const auto old = collidingPairs(graph, evaluatePose(graph, frame));
        const std::set<std::pair<int, int>> had(old.begin(), old.end());
        for (const auto &pair : now)
            if (!had.count(pair)) {
                EditResult refused = EditResult::refused(
                    QStringLiteral("at frame %1 balls %2 and %3 would collide")
                        .arg(frame)
                        .arg(pair.first)
                        .arg(pair.second));
                refused.refusal->collisions = {pair};
                return refused;
            }
    }
    return result;
}

} // namespace nereid
