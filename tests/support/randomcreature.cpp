#include "tests/support/randomcreature.h"

#include "model/edits.h"
#include "model/scene.h"

#include <cmath>
#include <random>
#include <unordered_map>

namespace nereid::test {

namespace {

Channel randomAngle(std::mt19937 &random, bool animate, double range)
{
    std::uniform_real_distribution<double> value(-range, range);
    if (!animate || random() % 2)
        return Channel(value(random));
    std::vector<Key> keys;
    double frame = 0;
    const int count = 2 + static_cast<int>(random() % 4);
    for (int i = 0; i < count; ++i) {
        Key key;
        key.frame = frame;
        key.value = value(random);
        key.interp = static_cast<Interpolation>(random() % 4);
        key.handles = static_cast<HandleType>(random() % 3); // the computed kinds
        keys.push_back(key);
        frame += 1 + static_cast<double>(random() % 24);
    }
    Channel channel;
    channel.setKeys(std::move(keys));
    channel.setExtrapolation(random() % 2 ? Extrapolation::Cycle : Extrapolation::Constant);
    return channel;
}

} // namespace

BallGraph randomGraph(std::uint32_t seed, const RandomGraphOptions &options)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> radius(options.minRadius, options.maxRadius);
    std::uniform_real_distribution<double> unit(-1, 1);
    std::vector<Ball> balls;
    std::unordered_map<int, int> indexOfId;
    for (int i = 0; i < options.balls; ++i) {
        Ball ball;
        ball.id = i * 3 + static_cast<int>(random() % 3); // ids need not be dense
        indexOfId[ball.id] = i;
        ball.radius = Channel(radius(random));
        const int maxKind = std::min(i, 3);
        const int kind = i == 0 ? 0 : static_cast<int>(random() % (maxKind + 1));
        if (kind == 0) {
            for (int axis = 0; axis < 3; ++axis)
                ball.translation[axis] = Channel(10 * unit(random));
            ball.rotation = QuatChannel(
                Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random) + 1.5)
                    .normalized());
        } else {
            // Parents: a random earlier ball and its ancestors first, so triplets and
            // quadruplets are mostly satisfiable; sometimes any earlier balls.
            std::vector<int> parents;
            int current = static_cast<int>(random() % i);
            while (static_cast<int>(parents.size()) < kind && current >= 0) {
                parents.push_back(balls[current].id);
                current
                    = balls[current].parents.empty() ? -1 : indexOfId[balls[current].parents[0]];
            }
            while (static_cast<int>(parents.size()) < kind) {
                const int other = balls[random() % i].id;
                if (std::find(parents.begin(), parents.end(), other) == parents.end())
                    parents.push_back(other);
            }
            ball.parents = parents;
            if (kind == 1) {
                ball.theta1 = randomAngle(random, options.animate, 90);
                ball.theta2 = randomAngle(random, options.animate, 90);
            } else if (kind == 2) {
                ball.phi = randomAngle(random, options.animate, 180);
            } else {
                ball.side = random() % 2 ? 1 : -1;
            }
        }
        balls.push_back(std::move(ball));
    }
    return BallGraph(std::move(balls));
}

BallGraph randomCreature(std::uint32_t seed, int balls)
{
    std::mt19937 random(seed);
    Ball root;
    root.id = 0;
    root.radius = Channel(1.0 + (random() % 100) / 100.0);
    Scene scene(BallGraph({root}), 0);
    int attempts = 0;
    while (scene.graph().size() < balls && attempts++ < balls * 20) {
        const std::vector<int> &order = scene.graph().order();
        const int id = scene.graph().atSlot(order[random() % order.size()]).id;
        EditResult edit;
        switch (random() % 8) {
        case 0:
            edit = insertBall(scene, id);
            break;
        case 1:
            edit = makeTriplet(scene, id);
            break;
        case 2:
            edit = makeQuadruplet(scene, id);
            break;
        case 3: {
            std::uniform_real_distribution<double> angle(-60, 60);
            edit
                = setDof(scene, id, random() % 2 ? Dof::Theta1 : Dof::Theta2, angle(random), false);
            break;
        }
        case 4: {
            std::uniform_real_distribution<double> factor(0.5, 1.3);
            const Ball &ball = *scene.graph().find(id);
            edit = setDof(scene,
                          id,
                          Dof::Radius,
                          std::clamp(ball.radius.staticValue() * factor(random), 0.1, 2.0),
                          false);
            break;
        }
        default:
            edit = addBall(scene, id);
            break;
        }
        applyEdit(scene, edit);
    }
    return scene.takeGraph();
}

BallGraph taperedChain(int n)
{
    std::vector<Ball> balls;
    Ball root;
    root.id = 0;
    balls.push_back(root);
    for (int i = 1; i <= n; ++i) {
        Ball b;
        b.id = i;
        b.parents = {i - 1};
        b.radius = Channel(1.0 - 0.04 * i);
        balls.push_back(b);
    }
    return BallGraph(balls);
}

BallGraph chain(int length, bool animate)
{
    std::vector<Ball> balls;
    balls.reserve(length + 1);
    Ball root;
    root.id = 0;
    root.radius = Channel(1.0);
    balls.push_back(root);
    for (int i = 1; i <= length; ++i) {
        Ball ball;
        ball.id = i;
        ball.parents = {i - 1};
        ball.radius = Channel(0.5);
        if (animate) {
            std::vector<Key> keys{{0, -5, Interpolation::CatmullRom},
                                  {12, 5, Interpolation::CatmullRom},
                                  {24, -5, Interpolation::CatmullRom}};
            ball.theta1.setKeys(keys);
            ball.theta1.setExtrapolation(Extrapolation::Cycle);
            ball.theta2.setKeys(keys);
            ball.theta2.setExtrapolation(Extrapolation::Cycle);
            ball.radius.setKeys(
                {{0, 0.5, Interpolation::Linear}, {24, 0.45, Interpolation::Linear}});
        } else {
            ball.theta2 = Channel(1.0);
        }
        balls.push_back(std::move(ball));
    }
    return BallGraph(std::move(balls));
}

BallGraph forest(int roots, int length, const ForestOptions &options)
{
    std::vector<Ball> balls;
    balls.reserve(static_cast<std::size_t>(roots) * (length + 1));
    int id = 0;
    const int side = static_cast<int>(std::ceil(std::sqrt(roots)));
    for (int r = 0; r < roots; ++r) {
        Ball root;
        root.id = id++;
        root.radius = Channel(0.5);
        root.translation[0] = Channel(options.spacing * (r % side));
        root.translation[1] = Channel(options.spacing * (r / side));
        balls.push_back(root);
        for (int k = 0; k < length; ++k) {
            Ball ball;
            ball.id = id++;
            ball.parents = {id - 2};
            ball.radius = Channel(0.3);
            ball.theta1 = Channel(k == 0 ? -90 : options.bend);
            if (options.animate) {
                ball.theta2.setKeys({Key{0, -4}, Key{24, 4}, Key{48, -4}});
                ball.theta2.setExtrapolation(Extrapolation::Cycle);
            }
            balls.push_back(std::move(ball));
        }
    }
    return BallGraph(std::move(balls));
}

} // namespace nereid::test
