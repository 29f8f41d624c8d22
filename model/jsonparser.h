#pragma once

#include "model/jsonvalue.h"
#include <QByteArray>

#include <QString>

#include <optional>

namespace nereid {

/// Parses JSON text into a JsonTree. Unlike QJsonDocument it reads every number exactly
/// (std::from_chars), so shortest-form numbers written by the saver read back bit for bit, and
/// it reports errors as "line L, column C: what". Nesting deeper than 256 levels is refused.
std::optional<JsonTree> parseJson(const QByteArray &text, QString *error);

} // namespace nereid
