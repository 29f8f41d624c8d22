#include "app/cli/framerange.h"

#include <QStringList>

#include <cmath>

namespace nereid {

std::optional<double> parseFrame(const QString &text)
{
    bool ok = false;
    const double frame = text.toDouble(&ok);
    if (!ok || !std::isfinite(frame))
        return std::nullopt;
    return frame;
}

std::optional<std::vector<double>> parseFrameRange(const QString &text)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    if (parts.size() != 2)
        return std::nullopt;
    const auto first = parseFrame(parts[0]);
    const auto last = parseFrame(parts[1]);
    if (!first || !last || *first > *last || std::floor(*first) != *first
        || std::floor(*last) != *last || *last - *first > 1e6)
        return std::nullopt;
    std::vector<double> frames;
    for (double f = *first; f <= *last; f += 1)
        frames.push_back(f);
    return frames;
}

} // namespace nereid
