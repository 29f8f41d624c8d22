#include "model/graphchange.h"

namespace nereid {

GraphChange GraphChange::inverted() const
{
    GraphChange result;
    result.balls.reserve(balls.size());
    for (const BallChange &change : balls)
        result.balls.push_back({change.id, change.after, change.before, change.position});
    return result;
}

void GraphChange::replace(const Ball &before, const Ball &after)
{
    for (BallChange &change : balls) {
        if (change.id == before.id) {
            change.after = after;
            return;
        }
    }
    balls.push_back({before.id, before, after, -1});
}

} // namespace nereid
