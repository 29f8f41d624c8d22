#include "model/edits.h"

#include "model/kinematics.h"

#include <cmath>
#include <numbers>

namespace nereid {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

QString noBall(int id)
{
    return QStringLiteral("no ball has id %1").arg(id);
}

ParentPlacements placementsOf(const Scene &scene, const std::vector<int> &parentIds)
{
    ParentPlacements placements;
    for (std::size_t i = 0; i < parentIds.size() && i < 3; ++i) {
        const int slot = scene.graph().slotOf(parentIds[i]);
        placements.centers[i] = &scene.pose().centers[slot];
        placements.axes[i] = &scene.pose().axes[slot];
        placements.radii[i] = scene.pose().radii[slot];
    }
    return placements;
}

const Eigen::Vector3d &centerOf(const Scene &scene, int id)
{
    return scene.pose().centers[scene.graph().slotOf(id)];
}

const Eigen::Matrix3d &axesOf(const Scene &scene, int id)
{
    return scene.pose().axes[scene.graph().slotOf(id)];
}

/// Resets the DOFs that do not belong to the ball's (new) kind to their neutral values.
void neutralizeForeignDofs(Ball &ball)
{
    const BallKind kind = ball.kind();
    for (Dof dof : {Dof::TranslationX,
                    Dof::TranslationY,
                    Dof::TranslationZ,
                    Dof::Theta1,
                    Dof::Theta2,
                    Dof::Phi}) {
        if (!dofBelongsTo(dof, kind))
            *ball.channel(dof) = Channel();
    }
    if (kind != BallKind::Ball0)
        ball.rotation = QuatChannel();
    if (kind != BallKind::Ball3)
        ball.side = 1;
}

/// Points the Ball1 \a ball at \a direction from its parent: its angles at the current frame
/// become those of the direction, every key shifted by the same amount.
void aimBall1(Ball &ball, const Scene &scene, const Eigen::Vector3d &direction)
{
    const int parent = ball.primaryParent();
    Eigen::Vector3d dir = direction;
    if (dir.norm() < 1e-12)
        dir = axesOf(scene, parent).col(0);
    const Eigen::Vector2d angles = anglesForDirection(axesOf(scene, parent), dir);
    const double frame = scene.frame();
    ball.theta1.offsetValues(angles.x() - ball.theta1.evaluate(frame));
    ball.theta2.offsetValues(angles.y() - ball.theta2.evaluate(frame));
}

/// Turns \a ball, whose parents are being cut to \a newParents (at least one), into the kind
/// that fits, keeping it as close as it can to \a oldCenter.
void reattach(Ball &ball,
              const Scene &scene,
              std::vector<int> newParents,
              const Eigen::Vector3d &oldCenter)
{
    const BallKind oldKind = ball.kind();
    ball.parents = std::move(newParents);
    switch (ball.kind()) {
    case BallKind::Ball1:
        if (oldKind != BallKind::Ball1) {
            ball.theta1 = Channel();
            ball.theta2 = Channel();
        }
        aimBall1(ball, scene, oldCenter - centerOf(scene, ball.parents[0]));
        break;
    case BallKind::Ball2:
        ball.phi = Channel(phiNearest(oldCenter, placementsOf(scene, ball.parents)));
        break;
    default:
        break;
    }
    neutralizeForeignDofs(ball);
}

/// Whether the candidate ball (center, radius) fits next to \a parentId.
Eigen::Vector3d freeDirection(const Scene &scene, int parentId, double radius, bool *found)
{
    const Eigen::Matrix3d &axes = axesOf(scene, parentId);
    const Eigen::Vector3d &center = centerOf(scene, parentId);
    const double distance = scene.pose().radii[scene.graph().slotOf(parentId)] + radius;
    // Rings of directions around the parent's x axis, nearest first.
    for (int ring = 0; ring <= 36; ++ring) {
        const double polar = ring * 5.0 * kDegree;
        const int steps = ring == 0 || ring == 36
                              ? 1
                              : std::max(6, static_cast<int>(std::round(72 * std::sin(polar))));
        for (int step = 0; step < steps; ++step) {
            const double azimuth = 2 * std::numbers::pi * step / steps;
            const Eigen::Vector3d local(std::cos(polar),
                                        std::sin(polar) * std::cos(azimuth),
                                        std::sin(polar) * std::sin(azimuth));
            const Eigen::Vector3d direction = axes * local;
            if (!scene.collidesWithOthers(center + distance * direction, radius, {parentId})) {
                *found = true;
                return direction;
            }
        }
    }
    *found = false;
    return axes.col(0);
}

template<typename Function>
EditResult withBall(const Scene &scene, int id, Function function)
{
    const Ball *ball = scene.graph().find(id);
    if (!ball)
        return EditResult::refused(noBall(id));
    return function(*ball);
}

void keyOrSet(Channel &channel, double frame, double value, bool autoKey)
{
    if (channel.isAnimated() || autoKey) {
        // Key only what changes: a DOF a pose edit leaves where it was gets no new key.
        if (channel.keyIndexAt(frame) < 0 && std::abs(channel.evaluate(frame) - value) <= 1e-9)
            return;
        channel.setKey(frame, value);
    } else
        channel.setStaticValue(value);
}

} // namespace

EditResult EditResult::refused(const QString &reason)
{
    EditResult result;
    result.refusal = Refusal{reason, {}};
    return result;
}

EditResult addBall(const Scene &scene, int selectedId)
{
    return withBall(scene, selectedId, [&](const Ball &selected) {
        const double radius = 0.8 * scene.pose().radii[scene.graph().slotOf(selectedId)];
        bool found = false;
        const Eigen::Vector3d direction = freeDirection(scene, selectedId, radius, &found);
        if (!found)
            return EditResult::refused(
                QStringLiteral("no free direction around ball %1 for a new ball").arg(selected.id));
        Ball ball;
        ball.id = scene.graph().nextId();
        ball.parents = {selectedId};
        ball.radius = Channel(radius);
        const Eigen::Vector2d angles = anglesForDirection(axesOf(scene, selectedId), direction);
        ball.theta1 = Channel(angles.x());
        ball.theta2 = Channel(angles.y());
        EditResult result;
        result.newBallId = ball.id;
        result.change.balls.push_back({ball.id, std::nullopt, ball, scene.graph().size()});
        return result;
    });
}

EditResult insertBall(const Scene &scene, int selectedId)
{
    return withBall(scene, selectedId, [&](const Ball &selected) {
        const BallGraph &graph = scene.graph();
        const Ball *child = nullptr;
        for (int childId : graph.children(selected.id)) {
            const Ball *candidate = graph.find(childId);
            if (candidate->kind() == BallKind::Ball1) {
                child = candidate;
                break;
            }
        }
        if (!child)
            return addBall(scene, selectedId);
        const double frame = scene.frame();
        Ball inserted;
        inserted.id = graph.nextId();
        inserted.parents = {selected.id};
        inserted.radius
            = Channel((selected.radius.evaluate(frame) + child->radius.evaluate(frame)) / 2);
        inserted.theta1 = child->theta1;
        inserted.theta2 = child->theta2;
        Ball moved = *child;
        moved.parents = {inserted.id};
        moved.theta1 = Channel();
        moved.theta2 = Channel();
        EditResult result;
        result.newBallId = inserted.id;
        result.change.balls.push_back(
            {inserted.id, std::nullopt, inserted, graph.positionOf(child->id)});
        result.change.replace(*child, moved);
        return result;
    });
}

EditResult deleteBall(const Scene &scene, int selectedId)
{
    return withBall(scene, selectedId, [&](const Ball &selected) {
        const BallGraph &graph = scene.graph();
        EditResult result;
        const int parent = selected.primaryParent();
        const std::vector<int> children = graph.children(selected.id);
        int promoted = -1;
        if (parent < 0 && !children.empty()) {
            // A deleted root hands its place to its first child.
            promoted = children.front();
            const Ball &first = *graph.find(promoted);
            Ball root = first;
            const int slot = graph.slotOf(promoted);
            const Eigen::Vector3d &c = scene.pose().centers[slot];
            root.parents.clear();
            neutralizeForeignDofs(root);
            for (int axis = 0; axis < 3; ++axis)
                root.translation[axis] = Channel(c[axis]);
            root.rotation = QuatChannel(Eigen::Quaterniond(scene.pose().axes[slot]).normalized());
            result.change.replace(first, root);
        }
        const int newParent = parent >= 0 ? parent : promoted;
        for (int dependentSlot : graph.dependentSlots(graph.slotOf(selected.id))) {
            const Ball &dependent = graph.atSlot(dependentSlot);
            if (dependent.id == promoted)
                continue;
            const Eigen::Vector3d &oldCenter = scene.pose().centers[dependentSlot];
            Ball changed = dependent;
            std::vector<int> remaining;
            if (dependent.kind() == BallKind::Ball1) {
                if (newParent < 0)
                    continue; // unreachable: a root's Ball1 children make a promoted ball
                remaining = {newParent};
            } else {
                for (int p : dependent.parents) {
                    if (p != selected.id)
                        remaining.push_back(p);
                }
            }
            reattach(changed, scene, remaining, oldCenter);
            result.change.replace(dependent, changed);
        }
        result.change.balls.push_back(
            {selected.id, selected, std::nullopt, graph.positionOf(selected.id)});
        return result;
    });
}

EditResult makeTriplet(const Scene &scene, int selectedId)
{
    return withBall(scene, selectedId, [&](const Ball &selected) {
        if (selected.kind() != BallKind::Ball1)
            return EditResult::refused(
                QStringLiteral("ball %1 is a %2; a triplet is made from a Ball1")
                    .arg(selected.id)
                    .arg(kindName(selected.kind())));
        const Ball &parent = *scene.graph().find(selected.primaryParent());
        if (parent.primaryParent() < 0)
            return EditResult::refused(
                QStringLiteral("ball %1 has no grandparent to make a triplet with")
                    .arg(selected.id));
        Ball changed = selected;
        reattach(changed, scene, {parent.id, parent.primaryParent()}, centerOf(scene, selected.id));
        EditResult result;
        result.change.replace(selected, changed);
        return result;
    });
}

EditResult makeQuadruplet(const Scene &scene, int selectedId)
{
    return withBall(scene, selectedId, [&](const Ball &selected) {
        const BallGraph &graph = scene.graph();
        if (selected.kind() != BallKind::Ball1)
            return EditResult::refused(
                QStringLiteral("ball %1 is a %2; a quadruplet is made from a Ball1")
                    .arg(selected.id)
                    .arg(kindName(selected.kind())));
        const Ball &c = *graph.find(selected.primaryParent());
        const Ball *b = c.primaryParent() >= 0 ? graph.find(c.primaryParent()) : nullptr;
        const Ball *a = b && b->primaryParent() >= 0 ? graph.find(b->primaryParent()) : nullptr;
        if (!a)
            return EditResult::refused(
                QStringLiteral("ball %1 needs a parent, grandparent and great-grandparent for a "
                               "quadruplet")
                    .arg(selected.id));
        Ball changed = selected;
        changed.parents = {c.id, b->id, a->id};
        neutralizeForeignDofs(changed);
        const ParentPlacements parents = placementsOf(scene, changed.parents);
        const Eigen::Vector3d &old = centerOf(scene, selected.id);
        changed.side = 1;
        const Placement plus = placeBall(changed, parents, scene.frame());
        changed.side = -1;
        const Placement minus = placeBall(changed, parents, scene.frame());
        if (!plus.satisfied)
            return EditResult::refused(
                QStringLiteral("ball %1 cannot touch balls %2, %3 and %4 at once")
                    .arg(selected.id)
                    .arg(c.id)
                    .arg(b->id)
                    .arg(a->id));
        changed.side = (plus.center - old).norm() <= (minus.center - old).norm() ? 1 : -1;
        EditResult result;
        result.change.replace(selected, changed);
        return result;
    });
}

EditResult scaleAngles(const Scene &scene, std::optional<int> selectedId, double factor)
{
    const BallGraph &graph = scene.graph();
    std::vector<int> ids;
    if (selectedId) {
        if (!graph.contains(*selectedId))
            return EditResult::refused(noBall(*selectedId));
        ids = graph.subtree(*selectedId);
    } else {
        for (int slot : graph.order())
            ids.push_back(graph.atSlot(slot).id);
    }
    EditResult result;
    for (int id : ids) {
        const Ball &ball = *graph.find(id);
        if (ball.kind() != BallKind::Ball1)
            continue;
        Ball changed = ball;
        changed.theta1.scaleValues(factor);
        changed.theta2.scaleValues(factor);
        if (!(changed == ball))
            result.change.replace(ball, changed);
    }
    return result;
}

EditResult setDof(const Scene &scene, int id, Dof dof, double value, bool autoKey)
{
    return withBall(scene, id, [&](const Ball &ball) {
        if (dof == Dof::Rotation || !dofBelongsTo(dof, ball.kind()))
            return EditResult::refused(QStringLiteral("ball %1 is a %2 and has no %3")
                                           .arg(id)
                                           .arg(kindName(ball.kind()), dofName(dof)));
        if (!std::isfinite(value))
            return EditResult::refused(
                QStringLiteral("%1 must be a finite number").arg(dofName(dof)));
        if (dof == Dof::Radius && value <= 0)
            return EditResult::refused(QStringLiteral("a radius must be greater than 0"));
        Ball changed = ball;
        keyOrSet(*changed.channel(dof), scene.frame(), value, autoKey);
        EditResult result;
        if (!(changed == ball))
            result.change.replace(ball, changed);
        return result;
    });
}

EditResult setRotation(const Scene &scene, int id, const Eigen::Quaterniond &q, bool autoKey)
{
    return withBall(scene, id, [&](const Ball &ball) {
        if (ball.kind() != BallKind::Ball0)
            return EditResult::refused(QStringLiteral("ball %1 is a %2; only a root has a rotation")
                                           .arg(id)
                                           .arg(kindName(ball.kind())));
        if (!(q.norm() > 1e-12) || !std::isfinite(q.norm()))
            return EditResult::refused(QStringLiteral("a rotation must be a non-zero quaternion"));
        Ball changed = ball;
        if (changed.rotation.isAnimated() || autoKey)
            changed.rotation.setKey(scene.frame(), q.normalized());
        else
            changed.rotation.setStaticValue(q.normalized());
        EditResult result;
        if (!(changed == ball))
            result.change.replace(ball, changed);
        return result;
    });
}

EditResult setTranslation(const Scene &scene, int id, const Eigen::Vector3d &t, bool autoKey)
{
    return withBall(scene, id, [&](const Ball &ball) {
        if (ball.kind() != BallKind::Ball0)
            return EditResult::refused(
                QStringLiteral("ball %1 is a %2; only a root has a translation")
                    .arg(id)
                    .arg(kindName(ball.kind())));
        if (!t.allFinite())
            return EditResult::refused(QStringLiteral("a translation must be finite"));
        Ball changed = ball;
        for (int axis = 0; axis < 3; ++axis)
            keyOrSet(changed.translation[axis], scene.frame(), t[axis], autoKey);
        EditResult result;
        if (!(changed == ball))
            result.change.replace(ball, changed);
        return result;
    });
}

EditResult moveTowardPoint(const Scene &scene, int id, const Eigen::Vector3d &target, bool autoKey)
{
    return withBall(scene, id, [&](const Ball &ball) {
        if (!target.allFinite())
            return EditResult::refused(QStringLiteral("the target point must be finite"));
        switch (ball.kind()) {
        case BallKind::Ball0:
            return setTranslation(scene, id, target, autoKey);
        case BallKind::Ball1: {
            const int parent = ball.primaryParent();
            const Eigen::Vector3d direction = target - centerOf(scene, parent);
            if (direction.norm() < 1e-12)
                return EditResult();
            const Eigen::Vector2d angles = anglesForDirection(axesOf(scene, parent), direction);
            Ball changed = ball;
            keyOrSet(changed.theta1, scene.frame(), angles.x(), autoKey);
            keyOrSet(changed.theta2, scene.frame(), angles.y(), autoKey);
            EditResult result;
            if (!(changed == ball))
                result.change.replace(ball, changed);
            return result;
        }
        case BallKind::Ball2:
            return setDof(scene,
                          id,
                          Dof::Phi,
                          phiNearest(target, placementsOf(scene, ball.parents)),
                          autoKey);
        case BallKind::Ball3:
            break;
        }
        return EditResult::refused(
            QStringLiteral("ball %1 is held by its three parents; move one of them").arg(id));
    });
}

EditResult reparentBall(const Scene &scene, int id, int newParentId)
{
    return withBall(scene, id, [&](const Ball &ball) {
        const BallGraph &graph = scene.graph();
        if (!graph.contains(newParentId))
            return EditResult::refused(noBall(newParentId));
        if (ball.kind() != BallKind::Ball0 && ball.kind() != BallKind::Ball1)
            return EditResult::refused(
                QStringLiteral("ball %1 is a %2; only a root or a Ball1 can be re-parented")
                    .arg(id)
                    .arg(kindName(ball.kind())));
        if (newParentId == id || graph.isAncestor(id, newParentId))
            return EditResult::refused(
                QStringLiteral("ball %1 is below ball %2: re-parenting would make a cycle")
                    .arg(newParentId)
                    .arg(id));
        if (ball.primaryParent() == newParentId)
            return EditResult();
        Ball changed = ball;
        changed.parents = {newParentId};
        changed.theta1 = Channel();
        changed.theta2 = Channel();
        neutralizeForeignDofs(changed);
        aimBall1(changed, scene, centerOf(scene, id) - centerOf(scene, newParentId));
        EditResult result;
        result.change.replace(ball, changed);
        return result;
    });
}

std::optional<Refusal> applyEdit(Scene &scene, const EditResult &edit)
{
    if (edit.refusal)
        return edit.refusal;
    if (edit.change.isEmpty())
        return std::nullopt;
    return scene.tryApply(edit.change);
}

std::optional<EditOperation> editOperationFromName(const QString &name)
{
    for (EditOperation operation : {EditOperation::Add,
                                    EditOperation::Insert,
                                    EditOperation::Delete,
                                    EditOperation::Triplet,
                                    EditOperation::Quadruplet,
                                    EditOperation::Smooth,
                                    EditOperation::Unsmooth}) {
        if (editOperationName(operation) == name)
            return operation;
    }
    return std::nullopt;
}

QString editOperationName(EditOperation operation)
{
    switch (operation) {
    case EditOperation::Add:
        return QStringLiteral("add");
    case EditOperation::Insert:
        return QStringLiteral("insert");
    case EditOperation::Delete:
        return QStringLiteral("delete");
    case EditOperation::Triplet:
        return QStringLiteral("triplet");
    case EditOperation::Quadruplet:
        return QStringLiteral("quadruplet");
    case EditOperation::Smooth:
        return QStringLiteral("smooth");
    case EditOperation::Unsmooth:
        return QStringLiteral("unsmooth");
    }
    return {};
}

EditResult runEdit(const Scene &scene, EditOperation operation, std::optional<int> ballId)
{
    if (operation == EditOperation::Smooth)
        return scaleAngles(scene, ballId, kSmoothFactor);
    if (operation == EditOperation::Unsmooth)
        return scaleAngles(scene, ballId, 1.0 / kSmoothFactor);
    if (!ballId)
        return EditResult::refused(
            QStringLiteral("%1 needs the id of a ball").arg(editOperationName(operation)));
    switch (operation) {
    case EditOperation::Add:
        return addBall(scene, *ballId);
    case EditOperation::Insert:
        return insertBall(scene, *ballId);
    case EditOperation::Delete:
        return deleteBall(scene, *ballId);
    case EditOperation::Triplet:
        return makeTriplet(scene, *ballId);
    case EditOperation::Quadruplet:
        return makeQuadruplet(scene, *ballId);
    default:
        break;
    }
    return EditResult::refused(QStringLiteral("unknown edit"));
}

} // namespace nereid
