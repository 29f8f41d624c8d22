#pragma once

#include <QByteArray>

namespace nereid {

/// Appends \a value as the shortest JSON number that reads back as the same double
/// (integers without a fraction, never "-0").
void appendJsonNumber(QByteArray &out, double value);

} // namespace nereid
