#pragma once

#include "model/edits.h"

namespace nereid {

// Edits the editor needs beyond model/edits.h. Pure functions like those: a change or a refusal.

/// Gives ball \a id the name \a name (a replacement of the ball).
EditResult renameBall(const Scene &scene, int id, const QString &name);

/// Whether the channel of \a dof of ball \a id has a key at the scene's frame.
bool hasKeyAtFrame(const Scene &scene, int id, Dof dof);

/// Keys \a dof (scalar DOFs and Rotation) at the current frame with its current value, or
/// removes the key there when it has one.
EditResult toggleKey(const Scene &scene, int id, Dof dof);

} // namespace nereid
