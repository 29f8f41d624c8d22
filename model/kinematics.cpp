#include "model/kinematics.h"

#include "animation/curvemath.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nereid {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kDegenerate = 1e-9;

Eigen::Vector3d orthogonalizedOr(const Eigen::Vector3d &v,
                                 const Eigen::Vector3d &u,
                                 const Eigen::Vector3d &fallback)
{
    Eigen::Vector3d result;
    if (orthogonalize(v, u, &result))
        return result;
    if (orthogonalize(fallback, u, &result))
        return result;
    // u is parallel to both: any unit vector orthogonal to u.
    const Eigen::Vector3d other
        = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    orthogonalize(other, u, &result);
    return result;
}

Eigen::Matrix3d frameFrom(const Eigen::Vector3d &e1, const Eigen::Vector3d &e2)
{
    Eigen::Matrix3d axes;
    axes.col(0) = e1;
    axes.col(1) = e2;
    axes.col(2) = e1.cross(e2);
    return axes;
}

// The placements from DOF values (degrees), shared by placeBall() and the pose program.
Placement placeBall0(double x, double y, double z, const Eigen::Matrix3d &axes, double r)
{
    Placement placement;
    placement.radius = r;
    placement.center = {x, y, z};
    placement.axes = axes;
    return placement;
}

// Writes a Ball1's centre and axes; inlined into both placeBall() and the pose program's loop,
// so that both compute the same numbers.
[[gnu::always_inline]] inline void placeBall1Into(const Eigen::Vector3d &parentCenter,
                                                  const Eigen::Matrix3d &parentAxes,
                                                  double parentRadius,
                                                  double theta1,
                                                  double theta2,
                                                  double r,
                                                  Eigen::Vector3d &center,
                                                  Eigen::Matrix3d &axes)
{
    const double t1 = theta1 * kDegree;
    const double t2 = theta2 * kDegree;
    const double c1 = std::cos(t1), s1 = std::sin(t1), c2 = std::cos(t2), s2 = std::sin(t2);
    // axes = parentAxes · Ry(t1)·Rz(t2), a column at a time (the turn's (1, 2) entry is 0),
    // summing over the parent's axes in order as the matrix product does.
    const Eigen::Vector3d px = parentAxes.col(0);
    const Eigen::Vector3d py = parentAxes.col(1);
    const Eigen::Vector3d pz = parentAxes.col(2);
    axes.col(0) = px * (c1 * c2) + py * s2 + pz * (-s1 * c2);
    axes.col(1) = px * (-c1 * s2) + py * c2 + pz * (s1 * s2);
    axes.col(2) = px * s1 + pz * c1;
    center = parentCenter + (parentRadius + r) * axes.col(0);
}

Placement placeBall1(const ParentPlacements &parents, double theta1, double theta2, double r)
{
    Placement placement;
    placement.radius = r;
    placeBall1Into(*parents.centers[0],
                   *parents.axes[0],
                   parents.radii[0],
                   theta1,
                   theta2,
                   r,
                   placement.center,
                   placement.axes);
    return placement;
}

Placement placeBall2(const ParentPlacements &parents, double phiDegrees, double r)
{
    const Eigen::Vector3d &c0 = *parents.centers[0];
    const Eigen::Vector3d &c1 = *parents.centers[1];
    const Eigen::Matrix3d &axes0 = *parents.axes[0];
    const double l0 = parents.radii[0] + r;
    const double l1 = parents.radii[1] + r;
    const Eigen::Vector3d offset = c1 - c0;
    const double d = offset.norm();

    Placement placement;
    placement.radius = r;
    Eigen::Vector3d u;
    if (d < kDegenerate) {
        placement.satisfied = false;
        placement.center = c0 + l0 * axes0.col(0);
        u = axes0.col(0);
    } else {
        u = offset / d;
        const double x = (d * d + l0 * l0 - l1 * l1) / (2 * d);
        const double h2 = l0 * l0 - x * x;
        if (h2 < 0) {
            placement.satisfied = false;
            placement.center = c0 + l0 * u;
        } else {
            const double phi = phiDegrees * kDegree;
            const Eigen::Vector3d v = orthogonalizedOr(axes0.col(1), u, axes0.col(2));
            const Eigen::Vector3d w = u.cross(v);
            placement.center = c0 + x * u + std::sqrt(h2) * (std::cos(phi) * v + std::sin(phi) * w);
        }
    }
    Eigen::Vector3d e1 = placement.center - c0;
    e1 = e1.norm() < kDegenerate ? axes0.col(0) : Eigen::Vector3d(e1.normalized());
    const Eigen::Vector3d e2
        = orthogonalizedOr(d < kDegenerate ? axes0.col(1) : u, e1, axes0.col(1));
    placement.axes = frameFrom(e1, e2);
    return placement;
}

Placement placeBall3(const ParentPlacements &parents, int ballSide, double r)
{
    const Eigen::Vector3d &c0 = *parents.centers[0];
    const Eigen::Vector3d &c1 = *parents.centers[1];
    const Eigen::Vector3d &c2 = *parents.centers[2];
    const Eigen::Matrix3d &axes0 = *parents.axes[0];
    const double l0 = parents.radii[0] + r;
    const double l1 = parents.radii[1] + r;
    const double l2 = parents.radii[2] + r;

    Placement placement;
    placement.radius = r;
    // Trilateration in the frame ex (towards c1), ey (towards c2, in plane), ez = normal.
    const Eigen::Vector3d a = c1 - c0;
    const Eigen::Vector3d b = c2 - c0;
    const double d = a.norm();
    const Eigen::Vector3d normal = a.cross(b);
    if (d < kDegenerate || normal.norm() < kDegenerate * d * b.norm() + 1e-300) {
        // Coincident or collinear parents: no unique circle; stay finite.
        placement.satisfied = false;
        const Eigen::Vector3d ex = d < kDegenerate ? axes0.col(0) : Eigen::Vector3d(a / d);
        const Eigen::Vector3d side = orthogonalizedOr(axes0.col(1), ex, axes0.col(2));
        placement.center = c0 + l0 * (ballSide >= 0 ? side : Eigen::Vector3d(-side));
    } else {
        const Eigen::Vector3d ex = a / d;
        const double i = ex.dot(b);
        const Eigen::Vector3d ey = (b - i * ex).normalized();
        const Eigen::Vector3d ez = ex.cross(ey);
        const double j = ey.dot(b);
        const double x = (l0 * l0 - l1 * l1 + d * d) / (2 * d);
        const double y = (l0 * l0 - l2 * l2 + i * i + j * j) / (2 * j) - i * x / j;
        double z2 = l0 * l0 - x * x - y * y;
        if (z2 < 0) {
            placement.satisfied = false;
            z2 = 0;
        }
        const double z = std::sqrt(z2) * (ballSide >= 0 ? 1.0 : -1.0);
        placement.center = c0 + x * ex + y * ey + z * ez;
        if (!placement.satisfied) {
            // The in-plane point need not touch any parent; keep it finite and near c0.
            const Eigen::Vector3d toward = placement.center - c0;
            if (toward.norm() > kDegenerate)
                placement.center = c0 + l0 * toward.normalized();
        }
    }
    const Eigen::Vector3d g = (c0 + c1 + c2) / 3.0;
    Eigen::Vector3d e1 = placement.center - g;
    if (e1.norm() < kDegenerate)
        e1 = normal.norm() > 0 ? Eigen::Vector3d(normal.normalized()) : axes0.col(0);
    else
        e1.normalize();
    placement.axes = frameFrom(e1, orthogonalizedOr(a, e1, axes0.col(1)));
    return placement;
}

} // namespace

Eigen::Matrix3d rotationY(double degrees)
{
    return Eigen::AngleAxisd(degrees * kDegree, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Matrix3d rotationZ(double degrees)
{
    return Eigen::AngleAxisd(degrees * kDegree, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

bool orthogonalize(const Eigen::Vector3d &v, const Eigen::Vector3d &u, Eigen::Vector3d *out)
{
    const Eigen::Vector3d rest = v - v.dot(u) * u;
    const double length = rest.norm();
    if (!(length >= kDegenerate))
        return false;
    *out = rest / length;
    return true;
}

Eigen::Vector2d anglesForDirection(const Eigen::Matrix3d &parentAxes,
                                   const Eigen::Vector3d &direction)
{
    // R_P·Ry(t1)·Rz(t2)·e_x = R_P·(cos t1 cos t2, sin t2, −sin t1 cos t2).
    const Eigen::Vector3d local = (parentAxes.transpose() * direction).normalized();
    const double theta2 = std::asin(std::clamp(local.y(), -1.0, 1.0));
    const double theta1 = std::atan2(-local.z(), local.x());
    return {theta1 / kDegree, theta2 / kDegree};
}

double phiNearest(const Eigen::Vector3d &point, const ParentPlacements &parents)
{
    const Eigen::Vector3d &c0 = *parents.centers[0];
    const Eigen::Vector3d &c1 = *parents.centers[1];
    const Eigen::Matrix3d &axes0 = *parents.axes[0];
    const Eigen::Vector3d offset = c1 - c0;
    if (offset.norm() < kDegenerate)
        return 0;
    const Eigen::Vector3d u = offset.normalized();
    const Eigen::Vector3d v = orthogonalizedOr(axes0.col(1), u, axes0.col(2));
    const Eigen::Vector3d w = u.cross(v);
    const Eigen::Vector3d rel = point - c0;
    if (std::abs(rel.dot(v)) < kDegenerate && std::abs(rel.dot(w)) < kDegenerate)
        return 0;
    return std::atan2(rel.dot(w), rel.dot(v)) / kDegree;
}

Placement placeBall(const Ball &ball, const ParentPlacements &parents, double frame)
{
    const double r = ball.radius.evaluate(frame);
    switch (ball.kind()) {
    case BallKind::Ball0:
        return placeBall0(ball.translation[0].evaluate(frame),
                          ball.translation[1].evaluate(frame),
                          ball.translation[2].evaluate(frame),
                          ball.rotation.evaluate(frame).normalized().toRotationMatrix(),
                          r);
    case BallKind::Ball1:
        return placeBall1(parents, ball.theta1.evaluate(frame), ball.theta2.evaluate(frame), r);
    case BallKind::Ball2:
        return placeBall2(parents, ball.phi.evaluate(frame), r);
    case BallKind::Ball3:
        return placeBall3(parents, ball.side, r);
    }
    return {};
}

namespace {

void evaluateSlot(Pose &pose, const BallGraph &graph, int slot)
{
    const Ball &ball = graph.atSlot(slot);
    const std::array<int, 3> &parentSlots = graph.parentSlots(slot);
    ParentPlacements parents;
    for (int i = 0; i < 3 && parentSlots[i] >= 0; ++i) {
        parents.centers[i] = &pose.centers[parentSlots[i]];
        parents.axes[i] = &pose.axes[parentSlots[i]];
        parents.radii[i] = pose.radii[parentSlots[i]];
    }
    const Placement placement = placeBall(ball, parents, pose.frame);
    pose.centers[slot] = placement.center;
    pose.axes[slot] = placement.axes;
    pose.radii[slot] = placement.radius;
    pose.satisfied[slot] = placement.satisfied ? 1 : 0;
}

} // namespace

Pose evaluatePose(const BallGraph &graph, double frame)
{
    Pose pose;
    evaluatePoseInto(pose, graph, frame);
    return pose;
}

namespace {

/// Where a frame falls on one key-time track: holding a key's value, or inside a segment with
/// the weights every channel on the track interpolates with.
struct TrackState
{
    std::uint32_t index = 0; ///< the held key, or the segment's first key
    bool hold = true;
    double gap = 0;       ///< frames of the segment
    double toEnd = 0;     ///< b.frame - f
    double fromStart = 0; ///< f - a.frame
    std::array<double, 4> hermite{};
};

// Channel::evaluate's steps, split into the part every channel of a track shares ...
TrackState trackState(const PoseProgram::Track &track, const double *frames, double frame)
{
    TrackState state;
    const std::uint32_t n = track.count;
    if (n == 1)
        return state;
    const double f = extrapolatedFrame(frame, frames[0], frames[n - 1], track.extrapolation);
    if (f <= frames[0])
        return state;
    if (f >= frames[n - 1]) {
        state.index = n - 1;
        return state;
    }
    const std::uint32_t i
        = static_cast<std::uint32_t>(std::upper_bound(frames + 1, frames + n - 1, f) - frames) - 1;
    state.index = i;
    state.gap = frames[i + 1] - frames[i];
    if (!(state.gap > 0))
        return state;
    state.hold = false;
    state.toEnd = frames[i + 1] - f;
    state.fromStart = f - frames[i];
    state.hermite = hermiteBasis(state.fromStart / state.gap);
    return state;
}

// ... and the part that reads the channel's own numbers.
[[gnu::always_inline]] inline double channelValue(PoseProgram::Source source,
                                                  const double *values,
                                                  const TrackState &state,
                                                  std::uint32_t n)
{
    using Source = PoseProgram::Source;
    if (state.hold)
        return values[state.index];
    const std::uint32_t i = state.index;
    const double *tangents = values + n;
    const double *controls = values + n;
    if (source == Source::Mixed) {
        controls = values + 2 * n;
        switch (static_cast<Interpolation>(static_cast<int>(controls[4 * (n - 1) + i]))) {
        case Interpolation::Constant:
            source = Source::Constant;
            break;
        case Interpolation::Linear:
            source = Source::Linear;
            break;
        case Interpolation::CatmullRom:
            source = Source::CatmullRom;
            break;
        case Interpolation::Bezier:
            source = Source::Bezier;
            break;
        }
    }
    switch (source) {
    case Source::Static:
    case Source::Mixed:
    case Source::Constant:
        return values[i];
    case Source::Linear:
        return (values[i] * state.toEnd + values[i + 1] * state.fromStart) / state.gap;
    case Source::CatmullRom:
        return hermiteCombine(state.hermite,
                              values[i],
                              values[i + 1],
                              tangents[i] * state.gap,
                              tangents[i + 1] * state.gap);
    case Source::Bezier: {
        const double *c = controls + 4 * i;
        const double t = solveBezierParameter(state.fromStart, c[0], c[1], state.gap);
        return bezierValue(t, values[i], c[2], c[3], values[i + 1]);
    }
    }
    return values[i];
}

} // namespace

void evaluatePoseInto(Pose &pose, const BallGraph &graph, double frame)
{
    pose.frame = frame;
    pose.resize(graph.slotCount());
    const PoseProgram &program = graph.poseProgram();

    // Reused between calls (and per thread), so playback allocates nothing.
    thread_local std::vector<TrackState> states;
    states.resize(program.tracks.size());
    for (std::size_t k = 0; k < program.tracks.size(); ++k)
        states[k] = trackState(
            program.tracks[k], program.trackFrames.data() + program.tracks[k].frames, frame);
    const double *pool = program.pool.data();
    const auto value = [&](const PoseProgram::Step &step, std::size_t c) {
        if (step.sources[c] == PoseProgram::Source::Static)
            return pool[step.data[c]];
        const std::uint32_t track = step.tracks[c];
        return channelValue(
            step.sources[c], pool + step.data[c], states[track], program.tracks[track].count);
    };

    for (const PoseProgram::Step &step : program.steps) {
        const int slot = step.slot;
        const double r = value(step, 0);
        if (step.kind == static_cast<std::uint8_t>(BallKind::Ball1)) {
            // The common case, written straight into the pose.
            const int parent = step.parents[0];
            placeBall1Into(pose.centers[parent],
                           pose.axes[parent],
                           pose.radii[parent],
                           value(step, 1),
                           value(step, 2),
                           r,
                           pose.centers[slot],
                           pose.axes[slot]);
            pose.radii[slot] = r;
            pose.satisfied[slot] = 1;
            continue;
        }
        ParentPlacements parents;
        for (int i = 0; i < static_cast<int>(step.kind); ++i) {
            parents.centers[i] = &pose.centers[step.parents[i]];
            parents.axes[i] = &pose.axes[step.parents[i]];
            parents.radii[i] = pose.radii[step.parents[i]];
        }
        Placement placement;
        switch (static_cast<BallKind>(step.kind)) {
        case BallKind::Ball0:
            placement
                = placeBall0(value(step, 1),
                             value(step, 2),
                             value(step, 3),
                             step.rootAxes >= 0 ? program.rootAxes[step.rootAxes]
                                                : Eigen::Matrix3d(graph.atSlot(slot)
                                                                      .rotation.evaluate(frame)
                                                                      .normalized()
                                                                      .toRotationMatrix()),
                             r);
            break;
        case BallKind::Ball1:
        case BallKind::Ball2:
            placement = placeBall2(parents, value(step, 1), r);
            break;
        case BallKind::Ball3:
            placement = placeBall3(parents, step.side, r);
            break;
        }
        pose.centers[slot] = placement.center;
        pose.axes[slot] = placement.axes;
        pose.radii[slot] = placement.radius;
        pose.satisfied[slot] = placement.satisfied ? 1 : 0;
    }
    // Free slots hold no ball: radius 0 keeps them out of every check.
    if (graph.size() != graph.slotCount()) {
        for (int slot = 0; slot < graph.slotCount(); ++slot) {
            if (!graph.isSlotUsed(slot))
                pose.radii[slot] = 0;
        }
    }
}

void updatePose(Pose &pose, const BallGraph &graph, const std::vector<int> &slotList)
{
    if (pose.slotCount() < graph.slotCount())
        pose.resize(graph.slotCount());
    for (int slot : slotList)
        evaluateSlot(pose, graph, slot);
}

std::vector<int> affectedSlots(const BallGraph &graph, const std::vector<int> &slotList)
{
    // Collect the closure, then order it parents first with Kahn's algorithm restricted to it.
    std::vector<int> closure;
    std::vector<char> inClosure(graph.slotCount(), 0);
    for (int slot : slotList) {
        if (slot >= 0 && !inClosure[slot]) {
            inClosure[slot] = 1;
            closure.push_back(slot);
        }
    }
    for (std::size_t i = 0; i < closure.size(); ++i) {
        for (int dependent : graph.dependentSlots(closure[i])) {
            if (!inClosure[dependent]) {
                inClosure[dependent] = 1;
                closure.push_back(dependent);
            }
        }
    }
    std::vector<int> pending(graph.slotCount(), 0);
    for (int slot : closure) {
        for (int parent : graph.parentSlots(slot))
            pending[slot] += (parent >= 0 && inClosure[parent]) ? 1 : 0;
    }
    std::vector<int> ordered;
    ordered.reserve(closure.size());
    for (int slot : closure) {
        if (pending[slot] == 0)
            ordered.push_back(slot);
    }
    for (std::size_t i = 0; i < ordered.size(); ++i) {
        for (int dependent : graph.dependentSlots(ordered[i])) {
            if (inClosure[dependent] && --pending[dependent] == 0)
                ordered.push_back(dependent);
        }
    }
    return ordered;
}

} // namespace nereid
