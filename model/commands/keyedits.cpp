#include "model/commands/keyedits.h"

namespace nereid {

namespace {

QString noBall(int id)
{
    return QStringLiteral("no ball has id %1").arg(id);
}

} // namespace

EditResult renameBall(const Scene &scene, int id, const QString &name)
{
    const Ball *ball = scene.graph().find(id);
    if (!ball)
        return EditResult::refused(noBall(id));
    EditResult result;
    if (ball->name == name)
        return result;
    Ball changed = *ball;
    changed.name = name;
    result.change.replace(*ball, changed);
    return result;
}

bool hasKeyAtFrame(const Scene &scene, int id, Dof dof)
{
    const Ball *ball = scene.graph().find(id);
    if (!ball)
        return false;
    if (dof == Dof::Rotation)
        return ball->rotation.keyIndexAt(scene.frame()) >= 0;
    return ball->channel(dof)->keyIndexAt(scene.frame()) >= 0;
}

EditResult toggleKey(const Scene &scene, int id, Dof dof)
{
    const Ball *ball = scene.graph().find(id);
    if (!ball)
        return EditResult::refused(noBall(id));
    if (!dofBelongsTo(dof, ball->kind()))
        return EditResult::refused(QStringLiteral("ball %1 is a %2 and has no %3")
                                       .arg(id)
                                       .arg(kindName(ball->kind()), dofName(dof)));
    const double frame = scene.frame();
    Ball changed = *ball;
    if (dof == Dof::Rotation) {
        const int index = changed.rotation.keyIndexAt(frame);
        if (index >= 0)
            changed.rotation.removeKey(index);
        else
            changed.rotation.setKey(frame, changed.rotation.evaluate(frame));
    } else {
        Channel &channel = *changed.channel(dof);
        const int index = channel.keyIndexAt(frame);
        if (index >= 0)
            channel.removeKey(index);
        else
            channel.setKey(frame, channel.evaluate(frame));
    }
    EditResult result;
    if (!(changed == *ball))
        result.change.replace(*ball, changed);
    return result;
}

} // namespace nereid
