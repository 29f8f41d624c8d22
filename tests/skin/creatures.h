#pragma once

// Random collision-free creatures for the skin tests and benchmarks, built geometrically (the
// model library is not used): chains, branching trees, triplets (a ball touching two touching
// balls) and quadruplets (touching three), radii 0.1..2, with some bends near the collision
// limit. A creature is a list of ball recipes evaluated at a pose, so a pose change keeps the
// structure and moves the balls.

#include "skin/skininput.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

namespace nereid::testing {

// How one ball is placed: kind 0 a root, 1 at `dir` from parent p[0], 2 touching p[0] and p[1]
// at angle phi, 3 touching p[0], p[1], p[2] on `side`.
struct BallRecipe
{
    int kind = 0;
    int p[3] = {-1, -1, -1};
    double radius = 1;
    Eigen::Vector3d dir = Eigen::Vector3d::UnitX();
    double phi = 0;
    int side = 1;
};

struct Creature
{
    std::vector<BallRecipe> balls;
    std::vector<std::pair<int, int>> links;
};

inline Eigen::Vector3d perpendicularTo(const Eigen::Vector3d &u)
{
    const Eigen::Vector3d a
        = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return (a - a.dot(u) * u).normalized();
}

// Centre of a ball of radius r touching balls (ca, ra) and (cb, rb), at angle phi.
inline std::optional<Eigen::Vector3d> touchTwo(const Eigen::Vector3d &ca,
                                               double ra,
                                               const Eigen::Vector3d &cb,
                                               double rb,
                                               double r,
                                               double phi)
{
    const double l0 = ra + r, l1 = rb + r;
    const double d = (cb - ca).norm();
    if (d <= 0)
        return std::nullopt;
    const Eigen::Vector3d u = (cb - ca) / d;
    const double x = (d * d + l0 * l0 - l1 * l1) / (2 * d);
    const double h2 = l0 * l0 - x * x;
    if (h2 < 0)
        return std::nullopt;
    const Eigen::Vector3d v = perpendicularTo(u);
    const Eigen::Vector3d w = u.cross(v);
    return ca + x * u + std::sqrt(h2) * (std::cos(phi) * v + std::sin(phi) * w);
}

// Centre of a ball of radius r touching three balls (trilateration), on `side`.
inline std::optional<Eigen::Vector3d> touchThree(
    const SkinBall &a, const SkinBall &b, const SkinBall &c, double r, int side)
{
    const double r1 = a.radius + r, r2 = b.radius + r, r3 = c.radius + r;
    const Eigen::Vector3d p1 = a.center, p2 = b.center, p3 = c.center;
    const double d = (p2 - p1).norm();
    if (d <= 0)
        return std::nullopt;
    const Eigen::Vector3d ex = (p2 - p1) / d;
    const double i = ex.dot(p3 - p1);
    Eigen::Vector3d ey = p3 - p1 - i * ex;
    const double j = ey.norm();
    if (j < 1e-9)
        return std::nullopt;
    ey /= j;
    const Eigen::Vector3d ez = ex.cross(ey);
    const double x = (r1 * r1 - r2 * r2 + d * d) / (2 * d);
    const double y = (r1 * r1 - r3 * r3 + i * i + j * j) / (2 * j) - i / j * x;
    const double z2 = r1 * r1 - x * x - y * y;
    if (z2 < 0)
        return std::nullopt;
    return p1 + x * ex + y * ey + side * std::sqrt(z2) * ez;
}

inline bool isLinked(const Creature &c, int i, int j)
{
    for (const auto &[a, b] : c.links)
        if ((a == i && b == j) || (a == j && b == i))
            return true;
    return false;
}

// Clearance of ball i against every unlinked ball j < i (negative: collision, spec section 5).
inline double clearance(const Creature &cr, const std::vector<SkinBall> &balls, int i)
{
    double best = 1e300;
    for (int j = 0; j < i; ++j) {
        if (isLinked(cr, i, j))
            continue;
        const double gap = (balls[size_t(i)].center - balls[size_t(j)].center).norm()
                           - balls[size_t(i)].radius - balls[size_t(j)].radius
                           + 1e-4 * std::min(balls[size_t(i)].radius, balls[size_t(j)].radius);
        best = std::min(best, gap);
    }
    return best;
}

// Evaluates a creature's balls at their recipes; nullopt if some ball cannot be placed or an
// unlinked pair collides.
inline std::optional<SkinInput> evaluate(const Creature &cr)
{
    SkinInput in;
    in.links = cr.links;
    for (size_t i = 0; i < cr.balls.size(); ++i) {
        const BallRecipe &b = cr.balls[i];
        SkinBall ball;
        ball.radius = b.radius;
        if (b.kind == 0) {
            ball.center = Eigen::Vector3d::Zero();
        } else if (b.kind == 1) {
            const SkinBall &p = in.balls[size_t(b.p[0])];
            ball.center = p.center + (p.radius + b.radius) * b.dir;
        } else if (b.kind == 2) {
            const SkinBall &p0 = in.balls[size_t(b.p[0])];
            const SkinBall &p1 = in.balls[size_t(b.p[1])];
            auto c = touchTwo(p0.center, p0.radius, p1.center, p1.radius, b.radius, b.phi);
            if (!c)
                return std::nullopt;
            ball.center = *c;
        } else {
            auto c = touchThree(in.balls[size_t(b.p[0])],
                                in.balls[size_t(b.p[1])],
                                in.balls[size_t(b.p[2])],
                                b.radius,
                                b.side);
            if (!c)
                return std::nullopt;
            ball.center = *c;
        }
        if (!ball.center.allFinite())
            return std::nullopt;
        in.balls.push_back(ball);
        if (!(clearance(cr, in.balls, int(i)) >= 0))
            return std::nullopt;
    }
    return in;
}

inline Eigen::Vector3d randomUnit(std::mt19937_64 &rng)
{
    std::normal_distribution<double> g;
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    return v.norm() > 1e-9 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitX();
}

enum class CreatureShape { Chain, Tree, Triplets, Quadruplets };
// How a new ball's radius is drawn: near its parent's (0.6 to 1.4 times it, as a creature's
// parts taper), or anywhere from 0.1 to 2 whatever its parents' (a thin arm straight out of a
// big body: linked radii up to 20 times apart).
enum class RadiusSpread { NearParent, Independent };

// A random creature of `shape` with about `count` balls; deterministic in seed.
inline Creature randomCreature(std::uint64_t seed,
                               CreatureShape shape,
                               int count,
                               RadiusSpread spread = RadiusSpread::NearParent)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(0, 1);
    const auto radius = [&](double around) {
        if (spread == RadiusSpread::Independent)
            return 0.1 + 1.9 * uni(rng);
        return std::clamp(around * (0.6 + 0.8 * uni(rng)), 0.1, 2.0);
    };
    Creature cr;
    BallRecipe root;
    root.radius = 0.1 + 1.9 * uni(rng);
    cr.balls.push_back(root);
    std::vector<SkinBall> placed{{Eigen::Vector3d::Zero(), root.radius}};
    std::vector<Eigen::Vector3d> heading{randomUnit(rng)};

    const auto tryAdd = [&](BallRecipe b, std::vector<std::pair<int, int>> links) {
        Creature next = cr;
        next.balls.push_back(b);
        next.links.insert(next.links.end(), links.begin(), links.end());
        auto in = evaluate(next);
        if (!in)
            return false;
        cr = std::move(next);
        placed = in->balls;
        return true;
    };

    int attempts = 0;
    while (int(cr.balls.size()) < count && attempts++ < count * 40) {
        const int n = int(cr.balls.size());
        // Triplet and quadruplet balls head away from the root like their first parent's.
        while (heading.size() < cr.balls.size()) {
            const Eigen::Vector3d h = heading.back();
            heading.push_back(h);
        }
        const double pick = uni(rng);
        const bool makeTriplet
            = shape == CreatureShape::Triplets && pick < 0.4 && !cr.links.empty();
        const bool makeQuad
            = shape == CreatureShape::Quadruplets && pick < 0.4 && !cr.links.empty();
        if (makeTriplet || makeQuad) {
            // A linked pair (a, b); for a quadruplet also a ball touching both.
            const auto link
                = cr.links[size_t(uni(rng) * double(cr.links.size())) % cr.links.size()];
            BallRecipe t;
            t.kind = 2;
            t.p[0] = link.first;
            t.p[1] = link.second;
            t.radius = radius(
                0.5 * (placed[size_t(link.first)].radius + placed[size_t(link.second)].radius));
            t.phi = 2 * std::numbers::pi * uni(rng);
            if (!makeQuad) {
                tryAdd(t, {{n, link.first}, {n, link.second}});
                continue;
            }
            // Quadruplet: a triplet first, then a ball touching all three.
            if (!tryAdd(t, {{n, link.first}, {n, link.second}}))
                continue;
            BallRecipe q;
            q.kind = 3;
            q.p[0] = link.first;
            q.p[1] = link.second;
            q.p[2] = n;
            q.radius = radius(placed[size_t(n)].radius);
            q.side = uni(rng) < 0.5 ? 1 : -1;
            if (!tryAdd(q, {{n + 1, link.first}, {n + 1, link.second}, {n + 1, n}})) {
                q.side = -q.side;
                tryAdd(q, {{n + 1, link.first}, {n + 1, link.second}, {n + 1, n}});
            }
            continue;
        }
        // A Ball1: the chain's last ball, or any ball for a tree.
        const int parent = shape == CreatureShape::Chain ? n - 1 : int(uni(rng) * n) % n;
        BallRecipe b;
        b.kind = 1;
        b.p[0] = parent;
        b.radius = radius(placed[size_t(parent)].radius);
        // Bends: a heading turned by up to 70 degrees; sometimes the tightest valid of several,
        // near the collision limit.
        const bool tight = uni(rng) < 0.3;
        double bestClear = 1e300;
        std::optional<BallRecipe> chosen;
        for (int k = 0; k < (tight ? 24 : 1); ++k) {
            Eigen::Vector3d dir = (heading[size_t(parent)] + 1.2 * randomUnit(rng)).normalized();
            BallRecipe c = b;
            c.dir = dir;
            Creature next = cr;
            next.balls.push_back(c);
            next.links.emplace_back(n, parent);
            auto in = evaluate(next);
            if (!in)
                continue;
            const double cl = clearance(next, in->balls, n);
            if (!tight || cl < bestClear) {
                bestClear = cl;
                chosen = c;
            }
        }
        if (chosen && tryAdd(*chosen, {{n, parent}}))
            heading.push_back(chosen->dir);
    }
    return cr;
}

// The same creature at another pose: every Ball1 direction turned by up to maxDegrees about a
// random axis, every triplet angle moved. nullopt if that pose collides.
inline std::optional<Creature> reposed(const Creature &cr, std::uint64_t seed, double maxDegrees)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(-1, 1);
    Creature out = cr;
    for (auto &b : out.balls) {
        if (b.kind == 1) {
            const double angle = maxDegrees * std::numbers::pi / 180 * uni(rng);
            b.dir = (Eigen::AngleAxisd(angle, randomUnit(rng)) * b.dir).normalized();
        } else if (b.kind == 2) {
            b.phi += maxDegrees * std::numbers::pi / 180 * uni(rng);
        }
    }
    if (!evaluate(out))
        return std::nullopt;
    return out;
}

// The second pose the property tests skin creature `index` at: the first of up to eight
// reposings (seeds 77 * index + k, up to 30 degrees) that does not collide; nullopt if none.
inline std::optional<Creature> secondPose(const Creature &cr, std::uint64_t index)
{
    for (std::uint64_t k = 0; k < 8; ++k)
        if (auto other = reposed(cr, 77 * index + k, 30))
            return other;
    return std::nullopt;
}

// An octopus: a mantle of a few big balls (r 1.5..2) and eight tapering arms of `armBalls`
// balls each, r from 0.5 down to 0.1, curling; about 4 + 8 * armBalls balls.
inline SkinInput octopus(int armBalls = 12, double curl = 0.25)
{
    SkinInput in;
    in.balls.push_back({Eigen::Vector3d(0, 0, 0), 2.0});
    in.balls.push_back({Eigen::Vector3d(0, 0, 2.0 + 1.7), 1.7});
    in.links.emplace_back(0, 1);
    in.balls.push_back({Eigen::Vector3d(0, 0, 3.7 + 1.7 + 1.5), 1.5});
    in.links.emplace_back(1, 2);
    for (int arm = 0; arm < 8; ++arm) {
        const double az = 2 * std::numbers::pi * arm / 8;
        const Eigen::Vector3d out(std::cos(az), std::sin(az), 0);
        Eigen::Vector3d dir = (out - 0.9 * Eigen::Vector3d::UnitZ()).normalized();
        int parent = 0;
        for (int k = 0; k < armBalls; ++k) {
            const double r = 0.5 - 0.4 * k / std::max(1, armBalls - 1);
            const SkinBall &p = in.balls[size_t(parent)];
            const Eigen::Vector3d c = p.center + (p.radius + r) * dir;
            in.balls.push_back({c, r});
            const int idx = int(in.balls.size()) - 1;
            in.links.emplace_back(parent, idx);
            parent = idx;
            // Curl outwards and upwards towards the tip.
            dir = Eigen::AngleAxisd(curl, out.cross(Eigen::Vector3d::UnitZ()).normalized()) * dir;
        }
    }
    return in;
}

} // namespace nereid::testing
