#pragma once

#include <QString>

#include <optional>
#include <vector>

namespace nereid {

/// Parses a frame number ("12", "12.5"); empty when it is not a finite number.
std::optional<double> parseFrame(const QString &text);
/// Parses "A:B" into the whole frames A, A+1, ..., B (A ≤ B, both whole numbers).
std::optional<std::vector<double>> parseFrameRange(const QString &text);

} // namespace nereid
