#pragma once

#include "model/graphchange.h"
#include "model/scene.h"

#include <Eigen/Geometry>

#include <optional>

namespace nereid {

/// What an edit function produces: the change to make, or why it cannot be made. Collisions are
/// not checked here; Scene::tryApply (through applyEdit) does that for every edit alike.
struct EditResult
{
    GraphChange change;
    std::optional<Refusal> refusal;
    int newBallId = -1; ///< the ball an add/insert created, for selecting it

    bool isRefused() const { return refusal.has_value(); }
    static EditResult refused(const QString &reason);
};

// The edits of spec section 4, at the scene's current frame. Each returns the change or a refusal.
EditResult addBall(const Scene &scene, int selectedId);
EditResult insertBall(const Scene &scene, int selectedId);
EditResult deleteBall(const Scene &scene, int selectedId);
EditResult makeTriplet(const Scene &scene, int selectedId);
EditResult makeQuadruplet(const Scene &scene, int selectedId);
/// Multiplies every theta1/theta2 of the Ball1s in the subtree of \a selectedId (all balls when
/// empty) by \a factor: 0.95 smooths, 1/0.95 unsmooths.
EditResult scaleAngles(const Scene &scene, std::optional<int> selectedId, double factor);
inline constexpr double kSmoothFactor = 0.95;

/// Sets a scalar DOF (degrees for angles) at the current frame. An animated channel, or any
/// channel with \a autoKey, gets a key at the current frame; otherwise the static value changes.
EditResult setDof(const Scene &scene, int id, Dof dof, double value, bool autoKey);
EditResult setRotation(const Scene &scene, int id, const Eigen::Quaterniond &q, bool autoKey);
EditResult setTranslation(const Scene &scene, int id, const Eigen::Vector3d &t, bool autoKey);
/// Drag posing: a Ball1 turns about its parent toward \a target, a Ball2 turns `phi` toward it,
/// a root moves its centre to it; a Ball3 cannot be dragged.
EditResult moveTowardPoint(const Scene &scene, int id, const Eigen::Vector3d &target, bool autoKey);
/// Makes \a newParentId the primary (only) parent of the Ball1 or root \a id, keeping its world
/// direction from the new parent; refused when that would make a cycle.
EditResult reparentBall(const Scene &scene, int id, int newParentId);

/// Applies \a edit to \a scene when it is not refused and creates no new collision.
std::optional<Refusal> applyEdit(Scene &scene, const EditResult &edit);

/// The spec's command-line names of the structural edits.
enum class EditOperation { Add, Insert, Delete, Triplet, Quadruplet, Smooth, Unsmooth };
std::optional<EditOperation> editOperationFromName(const QString &name);
QString editOperationName(EditOperation operation);
/// Runs one of the named edits (Smooth/Unsmooth accept no ball: the whole model).
EditResult runEdit(const Scene &scene, EditOperation operation, std::optional<int> ballId);

} // namespace nereid
