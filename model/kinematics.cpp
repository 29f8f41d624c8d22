#include "model/kinematics.h"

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

Placement placeBall1(const Ball &ball, const ParentPlacements &parents, double frame, double r)
{
    const double t1 = ball.theta1.evaluate(frame) * kDegree;
    const double t2 = ball.theta2.evaluate(frame) * kDegree;
    const double c1 = std::cos(t1), s1 = std::sin(t1), c2 = std::cos(t2), s2 = std::sin(t2);
    Eigen::Matrix3d turn;
    turn << c1 * c2, -c1 * s2, s1, s2, c2, 0, -s1 * c2, s1 * s2, c1;
    Placement placement;
    placement.radius = r;
    placement.axes = *parents.axes[0] * turn;
    placement.center = *parents.centers[0] + (parents.radii[0] + r) * placement.axes.col(0);
    return placement;
}

Placement placeBall2(const Ball &ball, const ParentPlacements &parents, double frame, double r)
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
            const double phi = ball.phi.evaluate(frame) * kDegree;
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

Placement placeBall3(const Ball &ball, const ParentPlacements &parents, double r)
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
        placement.center = c0 + l0 * (ball.side >= 0 ? side : Eigen::Vector3d(-side));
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
        const double z = std::sqrt(z2) * (ball.side >= 0 ? 1.0 : -1.0);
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
    case BallKind::Ball0: {
        Placement placement;
        placement.radius = r;
        placement.center = {ball.translation[0].evaluate(frame),
                            ball.translation[1].evaluate(frame),
                            ball.translation[2].evaluate(frame)};
        placement.axes = ball.rotation.evaluate(frame).normalized().toRotationMatrix();
        return placement;
    }
    case BallKind::Ball1:
        return placeBall1(ball, parents, frame, r);
    case BallKind::Ball2:
        return placeBall2(ball, parents, frame, r);
    case BallKind::Ball3:
        return placeBall3(ball, parents, r);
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

void evaluatePoseInto(Pose &pose, const BallGraph &graph, double frame)
{
    pose.frame = frame;
    pose.resize(graph.slotCount());
    for (int slot : graph.evaluationOrder())
        evaluateSlot(pose, graph, slot);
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
