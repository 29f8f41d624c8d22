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

std::optional<std::vector<double>> parseFrameOptions(const QString &frameText,
                                                     const QString &rangeText,
                                                     QString *error)
{
    if (!frameText.isEmpty() && !rangeText.isEmpty()) {
        *error = QStringLiteral("give --frame or --frames, not both");
        return std::nullopt;
    }
    if (!rangeText.isEmpty()) {
        auto frames = parseFrameRange(rangeText);
        if (!frames)
            *error = QStringLiteral("--frames needs A:B with whole frames A ≤ B, found \"%1\"")
                         .arg(rangeText);
        return frames;
    }
    if (!frameText.isEmpty()) {
        const auto frame = parseFrame(frameText);
        if (!frame) {
            *error = QStringLiteral("--frame needs a number, found \"%1\"").arg(frameText);
            return std::nullopt;
        }
        return std::vector<double>{*frame};
    }
    return std::vector<double>{0.0};
}

} // namespace nereid
