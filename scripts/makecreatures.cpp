// nereid-make-creatures OUTDIR: writes the built-in example reef (fish, eel, jellyfish, manta,
// octopus) into OUTDIR with the model's own kinematics and swim-cycle generator, so the files
// are reproducible. Every creature is checked: every ball satisfied and no colliding pair at any
// whole frame of its cycle. Usage: build/.../scripts/nereid-make-creatures resources/creatures
#include "model/collisions.h"
#include "model/documentio.h"
#include "model/kinematics.h"
#include "model/swimedit.h"

#include <QDir>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>

namespace nereid {

namespace {

[[noreturn]] void fail(const QString &message)
{
    std::fprintf(stderr, "nereid-make-creatures: %s\n", qPrintable(message));
    std::exit(1);
}

// Rounds a stored number so the files stay readable.
double rounded(double v)
{
    return std::round(v * 1e4) / 1e4;
}

/// Builds a creature ball by ball, placing new balls from the pose at frame 0.
class CreatureBuilder
{
public:
    int root(const QString &name, double r, const Eigen::Quaterniond &rotation)
    {
        Ball ball;
        ball.id = nextId();
        ball.name = name;
        ball.radius = Channel(r);
        ball.rotation = QuatChannel(rotation);
        return push(std::move(ball));
    }

    /// A Ball1 child of \a parent pointing along the world \a direction.
    int toward(int parent, double r, const Eigen::Vector3d &direction, const QString &name = {})
    {
        const Pose pose = evaluatePose(graph(), 0);
        const Eigen::Matrix3d &axes = pose.axes[m_graph.slotOf(parent)];
        const Eigen::Vector2d angles = anglesForDirection(axes, direction.normalized());
        return child(parent, r, rounded(angles.x()), rounded(angles.y()), name);
    }

    /// A Ball1 child of \a parent with the given angles (degrees).
    int child(int parent, double r, double theta1, double theta2, const QString &name = {})
    {
        Ball ball;
        ball.id = nextId();
        ball.name = name;
        ball.parents = {parent};
        ball.radius = Channel(r);
        ball.theta1 = Channel(theta1);
        ball.theta2 = Channel(theta2);
        return push(std::move(ball));
    }

    /// A Ball2 on \a p0 and \a p1, turned to the place nearest the world point \a near.
    int triplet(int p0, int p1, double r, const Eigen::Vector3d &near, const QString &name = {})
    {
        const Pose pose = evaluatePose(graph(), 0);
        ParentPlacements parents;
        const int s0 = m_graph.slotOf(p0), s1 = m_graph.slotOf(p1);
        parents.centers[0] = &pose.centers[s0];
        parents.centers[1] = &pose.centers[s1];
        parents.axes[0] = &pose.axes[s0];
        parents.axes[1] = &pose.axes[s1];
        parents.radii[0] = pose.radii[s0];
        parents.radii[1] = pose.radii[s1];
        Ball ball;
        ball.id = nextId();
        ball.name = name;
        ball.parents = {p0, p1};
        ball.radius = Channel(r);
        ball.phi = Channel(rounded(phiNearest(near, parents)));
        return push(std::move(ball));
    }

    /// A Ball3 on three parents.
    int quadruplet(int p0, int p1, int p2, double r, int side, const QString &name = {})
    {
        Ball ball;
        ball.id = nextId();
        ball.name = name;
        ball.parents = {p0, p1, p2};
        ball.radius = Channel(r);
        ball.side = side;
        return push(std::move(ball));
    }

    void removeLast()
    {
        m_balls.pop_back();
        m_graph = BallGraph(m_balls);
    }

    Eigen::Vector3d center(int id, double frame = 0) const
    {
        return evaluatePose(m_graph, frame).centers[m_graph.slotOf(id)];
    }
    Eigen::Matrix3d axes(int id) const { return evaluatePose(m_graph, 0).axes[m_graph.slotOf(id)]; }

    const BallGraph &graph() const { return m_graph; }

    /// Writes a swim cycle on the chain from \a id, lowering the amplitude until the generator
    /// accepts it (no collision at any whole frame of the period).
    void swim(int id, SwimParameters params, Dof dof = Dof::Theta2)
    {
        for (int attempt = 0; attempt < 30; ++attempt) {
            Scene scene(m_graph, params.startFrame);
            const EditResult edit = generateSwimCycle(scene, id, params, dof);
            if (!edit.isRefused() && !applyEdit(scene, edit)) {
                m_graph = scene.takeGraph();
                m_balls.clear();
                for (int slot : m_graph.order())
                    m_balls.push_back(m_graph.atSlot(slot));
                std::fprintf(stderr,
                             "  swim on %d: amplitude %.3f body lengths\n",
                             id,
                             params.tailAmplitude);
                return;
            }
            params.tailAmplitude *= 0.85;
        }
        fail(QStringLiteral("no collision-free swim for chain %1").arg(id));
    }

    /// Whether the creature is satisfied and collision-free at every whole frame of [a, b].
    bool isClean(double a, double b, bool verbose = false) const
    {
        for (double f = a; f <= b; f += 1) {
            const Pose pose = evaluatePose(m_graph, f);
            for (int slot : m_graph.order())
                if (!pose.satisfied[slot]) {
                    if (verbose)
                        std::fprintf(stderr,
                                     "  frame %g: ball %d unsatisfied\n",
                                     f,
                                     m_graph.atSlot(slot).id);
                    return false;
                }
            const auto pairs = collidingPairs(m_graph, pose);
            if (!pairs.empty()) {
                if (verbose)
                    std::fprintf(stderr,
                                 "  frame %g: balls %d and %d collide\n",
                                 f,
                                 pairs.front().first,
                                 pairs.front().second);
                return false;
            }
        }
        return true;
    }

    void save(const QString &path, const QString &name, double lastFrame) const
    {
        if (!isClean(0, lastFrame, true))
            fail(QStringLiteral("%1 collides or is unsatisfied").arg(name));
        DocumentData data;
        data.name = name;
        data.fps = 24;
        data.firstFrame = 0;
        data.lastFrame = lastFrame;
        data.graph = m_graph;
        QString error;
        if (!saveDocument(data, path, &error))
            fail(error);
        std::fprintf(stderr, "wrote %s: %d balls\n", qPrintable(path), m_graph.size());
    }

private:
    int nextId() const { return int(m_balls.size()); }
    int push(Ball ball)
    {
        const int id = ball.id;
        m_balls.push_back(std::move(ball));
        m_graph = BallGraph(m_balls);
        return id;
    }

    std::vector<Ball> m_balls;
    BallGraph m_graph;
};

const Eigen::Vector3d kUp(0, 0, 1);

// Facing +x: the root's local x (along which chains grow) points back along -x.
Eigen::Quaterniond facingPlusX()
{
    return Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
}

/// A spine from the head back, returning the spine ids (head first).
std::vector<int> buildSpine(CreatureBuilder &b, const std::vector<double> &radii)
{
    std::vector<int> spine{b.root(QStringLiteral("head"), radii.front(), facingPlusX())};
    for (std::size_t i = 1; i < radii.size(); ++i)
        spine.push_back(
            b.child(spine.back(), radii[i], 0, 0, i == 1 ? QStringLiteral("body") : QString()));
    return spine;
}

void addEyes(CreatureBuilder &b, int head, double r)
{
    for (int side : {1, -1})
        b.toward(head,
                 r,
                 Eigen::Vector3d(0.75, 0.5 * side, 0.45),
                 side > 0 ? QStringLiteral("left eye") : QStringLiteral("right eye"));
}

void makeFish(const QString &dir)
{
    CreatureBuilder b;
    const std::vector<int> spine
        = buildSpine(b, {0.9, 1.0, 1.05, 1.0, 0.9, 0.76, 0.62, 0.5, 0.39, 0.3, 0.23});
    addEyes(b, spine[0], 0.2);
    const auto above = [&](int i, int j, double lift, double back) {
        return Eigen::Vector3d(0.5 * (b.center(i) + b.center(j)) + Eigen::Vector3d(-back, 0, lift));
    };
    // Dorsal fin: a row of triplets along the back, a second layer on top of the middle.
    const int d1 = b.triplet(
        spine[2], spine[3], 0.42, above(spine[2], spine[3], 2, 0), QStringLiteral("dorsal fin"));
    b.triplet(spine[3], spine[4], 0.4, above(spine[3], spine[4], 2, 0));
    b.triplet(spine[4], spine[5], 0.34, above(spine[4], spine[5], 2, 0));
    b.triplet(d1, spine[3], 0.26, above(spine[3], spine[3], 3, -0.3));
    // Anal fin underneath, pectoral fins on the sides behind the head.
    b.triplet(
        spine[6], spine[7], 0.28, above(spine[6], spine[7], -2, 0), QStringLiteral("anal fin"));
    for (int side : {1, -1}) {
        const Eigen::Vector3d at = 0.5 * (b.center(spine[0]) + b.center(spine[1]))
                                   + Eigen::Vector3d(0, 2.0 * side, -0.6);
        const int p
            = b.triplet(spine[0],
                        spine[1],
                        0.3,
                        at,
                        side > 0 ? QStringLiteral("left fin") : QStringLiteral("right fin"));
        b.triplet(p, spine[1], 0.22, b.center(p) + Eigen::Vector3d(-1, 0.6 * side, -0.3));
    }
    // Caudal fin: two lobes of triplets forking up and down from the tail.
    const int tail = spine.back(), beforeTail = spine[spine.size() - 2];
    for (int up : {1, -1}) {
        const int lobe = b.triplet(tail,
                                   beforeTail,
                                   0.3,
                                   b.center(tail) + Eigen::Vector3d(-0.3, 0, up),
                                   up > 0 ? QStringLiteral("tail fin") : QString());
        const int tip
            = b.triplet(lobe, tail, 0.24, b.center(lobe) + Eigen::Vector3d(-1, 0, 0.6 * up));
        b.triplet(tip, lobe, 0.18, b.center(tip) + Eigen::Vector3d(-1, 0, 0.5 * up));
    }
    SwimParameters params;
    params.style = SwimStyle::Carangiform;
    params.period = 24;
    params.tailAmplitude = 0.16;
    b.swim(spine[1], params);
    b.save(dir + QStringLiteral("/fish.nereid"), QStringLiteral("fish"), 24);
}

void makeEel(const QString &dir)
{
    CreatureBuilder b;
    std::vector<double> radii{0.5};
    const int n = 30;
    for (int i = 1; i < n; ++i) {
        const double s = double(i) / (n - 1);
        radii.push_back(rounded(0.48 - 0.3 * s * s));
    }
    const std::vector<int> spine = buildSpine(b, radii);
    addEyes(b, spine[0], 0.12);
    // A low dorsal ridge over the rear half.
    for (int i = n / 2; i + 1 < n; i += 2) {
        const Eigen::Vector3d top = 0.5 * (b.center(spine[i]) + b.center(spine[i + 1])) + kUp;
        b.triplet(spine[i],
                  spine[i + 1],
                  rounded(0.6 * radii[i + 1]),
                  top,
                  i == n / 2 ? QStringLiteral("dorsal fin") : QString());
    }
    SwimParameters params;
    params.style = SwimStyle::Anguilliform;
    params.period = 36;
    params.tailAmplitude = 0.1;
    b.swim(spine[1], params);
    b.save(dir + QStringLiteral("/eel.nereid"), QStringLiteral("eel"), 36);
}

void makeJellyfish(const QString &dir)
{
    CreatureBuilder b;
    // The bell's axis is the apex's local +y, turned to point down: ribs bend (theta2) in their
    // meridian plane, toward the axis as the bell contracts.
    const int apex = b.root(
        QStringLiteral("bell"),
        1.4,
        Eigen::Quaterniond(Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX())));
    const int ribs = 8;
    const std::vector<double> ribRadii{0.55, 0.5, 0.45, 0.4, 0.34};
    std::vector<std::vector<int>> rib(ribs);
    for (int k = 0; k < ribs; ++k) {
        const double azimuth = 360.0 * k / ribs;
        rib[k].push_back(b.child(
            apex, ribRadii[0], azimuth, 90 - 72, k == 0 ? QStringLiteral("rib") : QString()));
        for (std::size_t j = 1; j < ribRadii.size(); ++j)
            rib[k].push_back(b.child(rib[k].back(), ribRadii[j], 0, 14));
    }
    SwimParameters params;
    params.style = SwimStyle::JellyfishBell;
    params.period = 36;
    params.tailAmplitude = 0.2;
    for (int k = 0; k < ribs; ++k)
        b.swim(rib[k].front(), params);
    // The bell's web: quadruplets between neighbouring ribs, outside, each as large as fits
    // (satisfied and free at every frame of the pulse).
    for (std::size_t j = 0; j < ribRadii.size(); ++j) {
        for (int k = 0; k < ribs; ++k) {
            const int next = (k + 1) % ribs;
            const int third = j == 0 ? apex : rib[k][j - 1];
            bool placed = false;
            for (double r = 0.6; r >= 0.15 && !placed; r -= 0.05) {
                b.quadruplet(rib[k][j],
                             rib[next][j],
                             third,
                             rounded(r),
                             -1,
                             j == 0 && k == 0 ? QStringLiteral("web") : QString());
                placed = b.isClean(0, params.period);
                if (!placed)
                    b.removeLast();
            }
        }
    }
    // Short tentacles hanging from the margin.
    for (int k = 0; k < ribs; ++k) {
        int parent = rib[k].back();
        double r = 0.2;
        for (int j = 0; j < 5; ++j) {
            const int id = b.toward(
                parent, r, -kUp, j == 0 && k == 0 ? QStringLiteral("tentacle") : QString());
            if (!b.isClean(0, params.period)) {
                b.removeLast();
                break;
            }
            parent = id;
            r = rounded(r * 0.85);
        }
    }
    b.save(dir + QStringLiteral("/jellyfish.nereid"), QStringLiteral("jellyfish"), params.period);
}

void makeManta(const QString &dir)
{
    CreatureBuilder b;
    const int body = b.root(QStringLiteral("body"), 1.3, Eigen::Quaterniond::Identity());
    const int head = b.child(body, 1.0, 0, 0, QStringLiteral("head"));
    for (int side : {1, -1})
        b.triplet(head,
                  body,
                  0.4,
                  b.center(head) + Eigen::Vector3d(1, 1.2 * side, 0),
                  side > 0 ? QStringLiteral("left horn") : QStringLiteral("right horn"));
    // The tail: a few body balls backwards, then a thin whip.
    int back = b.child(body, 0.9, 180, 0, QStringLiteral("tail"));
    for (double r : {0.6, 0.35, 0.2, 0.15, 0.12, 0.1, 0.09, 0.08, 0.07})
        back = b.child(back, r, 0, 0);
    // Wings: a spar of Ball1s each side, flapping with theta1 (about the body's axis), broadened
    // by triplets ahead of and behind the spar.
    const std::vector<double> spar{0.95, 0.85, 0.75, 0.65, 0.55, 0.45, 0.36, 0.28};
    for (int side : {1, -1}) {
        std::vector<int> wing{
            b.child(body,
                    spar[0],
                    0,
                    90 * side,
                    side > 0 ? QStringLiteral("left wing") : QStringLiteral("right wing"))};
        for (std::size_t j = 1; j < spar.size(); ++j)
            wing.push_back(b.child(wing.back(), spar[j], 0, j < 4 ? -6 * side : 4 * side));
        for (std::size_t j = 0; j + 1 < wing.size(); ++j) {
            const Eigen::Vector3d mid = 0.5 * (b.center(wing[j]) + b.center(wing[j + 1]));
            const double r = rounded(0.9 * spar[j + 1]);
            b.triplet(wing[j], wing[j + 1], r, mid + Eigen::Vector3d(1, 0, 0));
            b.triplet(wing[j], wing[j + 1], rounded(0.9 * r), mid - Eigen::Vector3d(1, 0, 0));
        }
        SwimParameters params;
        params.style = SwimStyle::OctopusArm;
        params.period = 48;
        params.wavelength = 2.5;
        params.tailAmplitude = 0.3;
        b.swim(wing[1], params, Dof::Theta1);
    }
    b.save(dir + QStringLiteral("/manta.nereid"), QStringLiteral("manta"), 48);
}

// The octopus of scripts/make-octopus.py (a mantle of three balls, eight tapering arms of twelve
// balls curling down and out), now with an arm stroke travelling from base to tip.
void makeOctopus(const QString &dir)
{
    CreatureBuilder b;
    const int head = b.root(QStringLiteral("head"), 1.6, Eigen::Quaterniond::Identity());
    const int mantle = b.child(head, 1.9, -90, 0, QStringLiteral("mantle"));
    b.child(mantle, 1.35, 0, 0, QStringLiteral("mantle tip"));
    std::vector<int> arms;
    for (int arm = 0; arm < 8; ++arm) {
        const double azimuth = (45.0 * arm + 22.5) * std::numbers::pi / 180;
        const double elevation = -32.0 * std::numbers::pi / 180;
        Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth),
                                  std::cos(elevation) * std::sin(azimuth),
                                  std::sin(elevation));
        const Eigen::Vector3d outward(std::cos(azimuth), std::sin(azimuth), 0);
        int parent = head;
        double radius = 0.55;
        for (int k = 0; k < 12; ++k) {
            const int ball = b.toward(parent,
                                      rounded(radius),
                                      direction,
                                      k == 0 ? QStringLiteral("arm %1").arg(arm + 1) : QString());
            if (k == 0)
                arms.push_back(ball);
            // Curl: first downwards, then the tips sweep outwards.
            const Eigen::Vector3d x = b.axes(ball).col(0);
            direction = k < 5 ? Eigen::Vector3d(x + 0.16 * Eigen::Vector3d(0, 0, -1))
                              : Eigen::Vector3d(x + 0.14 * outward);
            parent = ball;
            radius *= 0.86;
        }
    }
    SwimParameters params;
    params.style = SwimStyle::OctopusArm;
    params.period = 48;
    params.tailAmplitude = 0.12;
    for (int arm : arms)
        b.swim(arm, params);
    b.save(dir + QStringLiteral("/octopus.nereid"), QStringLiteral("octopus"), 48);
}

} // namespace

} // namespace nereid

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: nereid-make-creatures OUTDIR\n");
        return 1;
    }
    const QString dir = QDir(QString::fromLocal8Bit(argv[1])).absolutePath();
    const std::vector<std::pair<const char *, std::function<void(const QString &)>>> makers{
        {"fish", nereid::makeFish},
        {"eel", nereid::makeEel},
        {"jellyfish", nereid::makeJellyfish},
        {"manta", nereid::makeManta},
        {"octopus", nereid::makeOctopus}};
    for (const auto &[name, make] : makers) {
        std::fprintf(stderr, "%s\n", name);
        make(dir);
    }
    return 0;
}
