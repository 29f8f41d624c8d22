#pragma once

#include "animation/channel.h"
#include "animation/quatchannel.h"

#include <QJsonObject>
#include <QString>

#include <array>
#include <vector>

namespace nereid {

/// The kind of a ball is its number of parents (spec section 1).
enum class BallKind { Ball0, Ball1, Ball2, Ball3 };

/// The degrees of freedom a ball can have; which ones belong to a ball depends on its kind.
enum class Dof { TranslationX, TranslationY, TranslationZ, Rotation, Radius, Theta1, Theta2, Phi };

/// One ball of a model: identity, parents (by id, primary first) and its DOF channels.
/// Channels of DOFs that do not belong to the ball's kind are kept neutral.
struct Ball
{
    int id = 0;
    QString name;
    std::vector<int> parents;
    Channel radius{1.0};
    std::array<Channel, 3> translation; ///< Ball0
    QuatChannel rotation;               ///< Ball0
    Channel theta1;                     ///< Ball1, degrees
    Channel theta2;                     ///< Ball1, degrees
    Channel phi;                        ///< Ball2, degrees
    int side = 1;                       ///< Ball3: +1 or -1
    QJsonObject unknownMembers;         ///< members of the file this program does not know, kept

    BallKind kind() const { return static_cast<BallKind>(parents.size()); }
    int primaryParent() const { return parents.empty() ? -1 : parents.front(); }
    bool hasParent(int parentId) const;

    /// The scalar channel of \a dof; nullptr for Rotation.
    Channel *channel(Dof dof);
    const Channel *channel(Dof dof) const;

    bool operator==(const Ball &other) const;
};

/// Whether \a dof is one of the DOFs of a ball of \a kind.
bool dofBelongsTo(Dof dof, BallKind kind);

/// The spec's name of a DOF ("theta1", "translation.x", ...), used in messages.
QString dofName(Dof dof);

/// The spec's name of a kind ("Ball0" ... "Ball3").
QString kindName(BallKind kind);

} // namespace nereid
