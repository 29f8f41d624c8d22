#include "model/jsonnumber.h"

#include <charconv>
#include <cmath>

namespace nereid {

void appendJsonNumber(QByteArray &out, double value)
{
    if (value == 0 || !std::isfinite(value))
        value = 0; // JSON has no -0, NaN or infinity; callers validate before writing
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, error == std::errc() ? end - buffer : 0);
}

} // namespace nereid
