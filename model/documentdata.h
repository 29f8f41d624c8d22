#pragma once

#include "model/ballgraph.h"

#include <QJsonObject>
#include <QString>

namespace nereid {

/// Everything a `.nereid` file holds (spec section 3), as plain values.
struct DocumentData
{
    QString name;
    double fps = 24;
    double firstFrame = 0;
    double lastFrame = 48;
    bool preserveVolume = true;
    QJsonObject skinUnknownMembers; ///< members of "skin" this program does not know, kept
    QJsonObject unknownMembers;     ///< top-level members this program does not know, kept
    BallGraph graph;
};

} // namespace nereid
