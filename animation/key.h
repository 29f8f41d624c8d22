#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

namespace nereid {

// How the segment from a key to the next one is shaped (spec section 2).
enum class Interpolation { Constant, Linear, CatmullRom, Bezier };

// How a key's Bézier handles are set: computed (AutoClamped, Auto, Vector) or as stored.
enum class HandleType { AutoClamped, Auto, Vector, Aligned, Free };

// What a channel does before its first and after its last key.
enum class Extrapolation { Constant, Cycle };

// Names used in documents: "constant", "linear", "catmull-rom", "bezier".
const char *interpolationName(Interpolation interp);
std::optional<Interpolation> interpolationFromName(std::string_view name);

// Names used in documents: "auto-clamped", "auto", "vector", "aligned", "free".
const char *handleTypeName(HandleType type);
std::optional<HandleType> handleTypeFromName(std::string_view name);

// Names used in documents: "constant", "cycle".
const char *extrapolationName(Extrapolation extrapolation);
std::optional<Extrapolation> extrapolationFromName(std::string_view name);

// Maps a frame into the key range [first, last]: clamped (constant) or wrapped with period
// last - first into [first, last) (cycle; an empty range is clamped).
inline double extrapolatedFrame(double frame, double first, double last, Extrapolation mode)
{
    const double period = last - first;
    if (mode == Extrapolation::Cycle && period > 0) {
        if (frame >= first && frame < last)
            return frame;
        const double local = frame - std::floor((frame - first) / period) * period;
        // Rounding can land a hair outside [first, last); both ends then mean the cycle start.
        return (local < first || local >= last) ? first : local;
    }
    return std::min(std::max(frame, first), last);
}

// One keyframe of a scalar channel.
struct Key
{
    double frame = 0;
    double value = 0;
    Interpolation interp = Interpolation::Linear; // shapes the segment from this key to the next
    HandleType handles = HandleType::AutoClamped;
    // Handle offsets [dframe, dvalue] from the key. For auto, auto-clamped and vector keys they
    // hold the handles Channel computed; for free and aligned keys they are as stored.
    Eigen::Vector2d left{0, 0};
    Eigen::Vector2d right{0, 0};

    bool operator==(const Key &) const = default;
};

} // namespace nereid
