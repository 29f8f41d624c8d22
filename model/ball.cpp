#include "model/ball.h"

#include <algorithm>

namespace nereid {

bool Ball::hasParent(int parentId) const
{
    return std::find(parents.begin(), parents.end(), parentId) != parents.end();
}

Channel *Ball::channel(Dof dof)
{
    return const_cast<Channel *>(std::as_const(*this).channel(dof));
}

const Channel *Ball::channel(Dof dof) const
{
    switch (dof) {
    case Dof::TranslationX:
        return &translation[0];
    case Dof::TranslationY:
        return &translation[1];
    case Dof::TranslationZ:
        return &translation[2];
    case Dof::Rotation:
        return nullptr;
    case Dof::Radius:
        return &radius;
    case Dof::Theta1:
        return &theta1;
    case Dof::Theta2:
        return &theta2;
    case Dof::Phi:
        return &phi;
    }
    return nullptr;
}

bool Ball::operator==(const Ball &other) const
{
    return id == other.id && name == other.name && parents == other.parents
           && radius == other.radius && translation == other.translation
           && rotation == other.rotation && theta1 == other.theta1 && theta2 == other.theta2
           && phi == other.phi && side == other.side && unknownMembers == other.unknownMembers;
}

bool dofBelongsTo(Dof dof, BallKind kind)
{
    switch (dof) {
    case Dof::Radius:
        return true;
    case Dof::TranslationX:
    case Dof::TranslationY:
    case Dof::TranslationZ:
    case Dof::Rotation:
        return kind == BallKind::Ball0;
    case Dof::Theta1:
    case Dof::Theta2:
        return kind == BallKind::Ball1;
    case Dof::Phi:
        return kind == BallKind::Ball2;
    }
    return false;
}

QString dofName(Dof dof)
{
    switch (dof) {
    case Dof::TranslationX:
        return QStringLiteral("translation.x");
    case Dof::TranslationY:
        return QStringLiteral("translation.y");
    case Dof::TranslationZ:
        return QStringLiteral("translation.z");
    case Dof::Rotation:
        return QStringLiteral("rotation");
    case Dof::Radius:
        return QStringLiteral("radius");
    case Dof::Theta1:
        return QStringLiteral("theta1");
    case Dof::Theta2:
        return QStringLiteral("theta2");
    case Dof::Phi:
        return QStringLiteral("phi");
    }
    return {};
}

QString kindName(BallKind kind)
{
    return QStringLiteral("Ball%1").arg(static_cast<int>(kind));
}

} // namespace nereid
