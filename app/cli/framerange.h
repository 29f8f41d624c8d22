#pragma once

#include <QString>

#include <optional>
#include <vector>

namespace nereid {

/// Parses a frame number ("12", "12.5"); empty when it is not a finite number.
std::optional<double> parseFrame(const QString &text);
/// Parses "A:B" into the whole frames A, A+1, ..., B (A ≤ B, both whole numbers).
std::optional<std::vector<double>> parseFrameRange(const QString &text);

/// The frames of a command's `--frame F` (\a frameText) or `--frames A:B` (\a rangeText), each
/// empty when not given; frame 0 when neither is. Empty, with \a error set, when both are given
/// or one does not parse.
std::optional<std::vector<double>> parseFrameOptions(const QString &frameText,
                                                     const QString &rangeText,
                                                     QString *error);

} // namespace nereid
