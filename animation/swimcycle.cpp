#include "animation/swimcycle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nereid {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

double smoothstep(double x)
{
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
}

// Bell pulse phases: contraction, expansion, rest (fractions of the cycle).
constexpr double kContract = 0.3;
constexpr double kExpand = 0.4;

// Peak sideways excursion of the planar chain's rear half over one cycle, for amplitude a0.
double tipExcursion(const SwimChain &chain, const SwimParameters &params, double a0)
{
    double peak = 0;
    const int samples = 48;
    for (int k = 0; k < samples; ++k) {
        const double t = params.startFrame + params.period * k / samples;
        // Only the sideways coordinate matters for the excursion.
        double heading = 0, y = 0;
        for (std::size_t j = 0; j < chain.jointPositions.size(); ++j) {
            heading += swimJointAngle(chain, params, a0, j, t) * std::numbers::pi / 180;
            y += chain.segmentLengths[j] * std::sin(heading);
            // Any point of the rear half: with λ near one body length the turns of a fixed-head
            // chain cancel at the very tip, and the rear body carries the swing.
            if (chain.jointPositions[j] >= 0.5 || j + 1 == chain.jointPositions.size())
                peak = std::max(peak, std::abs(y));
        }
    }
    return peak;
}

} // namespace

const char *swimStyleName(SwimStyle style)
{
    switch (style) {
    case SwimStyle::Anguilliform:
        return "anguilliform";
    case SwimStyle::Carangiform:
        return "carangiform";
    case SwimStyle::Thunniform:
        return "thunniform";
    case SwimStyle::OctopusArm:
        return "octopus-arm";
    case SwimStyle::JellyfishBell:
        return "jellyfish-bell";
    }
    return "";
}

std::optional<SwimStyle> swimStyleFromName(std::string_view name)
{
    for (SwimStyle s : {SwimStyle::Anguilliform,
                        SwimStyle::Carangiform,
                        SwimStyle::Thunniform,
                        SwimStyle::OctopusArm,
                        SwimStyle::JellyfishBell})
        if (name == swimStyleName(s))
            return s;
    return std::nullopt;
}

double presetWavelength(SwimStyle style)
{
    switch (style) {
    case SwimStyle::Anguilliform:
        return 0.65;
    case SwimStyle::Carangiform:
        return 1.0;
    case SwimStyle::Thunniform:
        return 1.3;
    case SwimStyle::OctopusArm:
        return 1.0;
    case SwimStyle::JellyfishBell:
        return 1.0;
    }
    return 1.0;
}

SwimParameters swimPreset(SwimStyle style)
{
    SwimParameters params;
    params.style = style;
    params.wavelength = presetWavelength(style);
    params.tailAmplitude = 0.2;
    // The bell's pulse has a rest and sharper turns than a sine: more keys follow it closely.
    params.keysPerCycle = style == SwimStyle::JellyfishBell ? 12 : 8;
    return params;
}

double swimEnvelope(SwimStyle style, double s)
{
    s = std::clamp(s, 0.0, 1.0);
    switch (style) {
    case SwimStyle::Anguilliform:
        return 0.35 + 0.65 * s; // grows from head to tail
    case SwimStyle::Carangiform:
        return 0.2 + 0.8 * smoothstep((s - 0.33) / 0.6); // rear third
    case SwimStyle::Thunniform:
        return 0.1 + 0.9 * smoothstep((s - 0.6) / 0.35); // the tail
    case SwimStyle::OctopusArm:
        return 0.6 + 0.4 * s;
    case SwimStyle::JellyfishBell:
        return 1.0 - 0.5 * s; // the bell's margin bends most at its root
    }
    return 1.0;
}

double swimPulse(SwimStyle style, double u)
{
    u -= std::floor(u);
    if (style != SwimStyle::JellyfishBell)
        return std::sin(kTwoPi * u);
    if (u < kContract) {
        const double x = std::sin(std::numbers::pi / 2 * u / kContract);
        return x * x;
    }
    if (u < kContract + kExpand) {
        const double x = std::cos(std::numbers::pi / 2 * (u - kContract) / kExpand);
        return x * x;
    }
    return 0; // rest after the expansion
}

double swimAngle(const SwimParameters &params, double a0, double s, double t)
{
    const double lambda
        = params.wavelength > 0 ? params.wavelength : presetWavelength(params.style);
    const double phase = (t - params.startFrame) / params.period;
    const double travel = params.style == SwimStyle::JellyfishBell ? 0.0 : s / lambda;
    return a0 * swimEnvelope(params.style, s) * swimPulse(params.style, phase - travel);
}

double swimJointAngle(
    const SwimChain &chain, const SwimParameters &params, double a0, std::size_t joint, double t)
{
    return chain.segmentLengths[joint] * swimAngle(params, a0, chain.jointPositions[joint], t);
}

double calibrateSwimAmplitude(const SwimChain &chain, const SwimParameters &params)
{
    // Scanned in terms of the largest joint turn the amplitude gives (at most 90°).
    double turnPerAmplitude = 0;
    for (std::size_t j = 0; j < chain.jointPositions.size(); ++j)
        turnPerAmplitude = std::max(turnPerAmplitude,
                                    chain.segmentLengths[j]
                                        * swimEnvelope(params.style, chain.jointPositions[j]));
    if (!(turnPerAmplitude > 0))
        return 0;
    // The smallest amplitude that reaches the excursion: scan up (larger angles can fold the
    // chain back, so the excursion is not monotonic), then bisect the last step.
    const double step = 0.5 / turnPerAmplitude, max = 90 / turnPerAmplitude;
    double lo = 0;
    for (double hi = step; hi <= max; hi += step) {
        if (tipExcursion(chain, params, hi) >= params.tailAmplitude) {
            for (int i = 0; i < 40; ++i) {
                const double mid = (lo + hi) / 2;
                (tipExcursion(chain, params, mid) < params.tailAmplitude ? lo : hi) = mid;
            }
            return (lo + hi) / 2;
        }
        lo = hi;
    }
    return max;
}

double periodFromStrouhal(double strouhal, double speed, double tailAmplitude, double fps)
{
    const double frequency = strouhal * speed / (2 * tailAmplitude); // cycles per second
    return fps / frequency;
}

std::vector<Channel> swimCycleChannels(const SwimChain &chain,
                                       const SwimParameters &params,
                                       const std::vector<double> &restValues)
{
    const double a0 = calibrateSwimAmplitude(chain, params);
    const int n = std::max(params.keysPerCycle, 3);
    const double step = params.period / n;
    std::vector<Channel> channels;
    for (std::size_t j = 0; j < chain.jointPositions.size(); ++j) {
        const double rest = j < restValues.size() ? restValues[j] : 0.0;
        std::vector<Key> keys;
        for (int k = 0; k <= n; ++k) {
            const double t = params.startFrame + step * k;
            // The seam key repeats the first exactly, so the cycle joins in value.
            const double tv = k == n ? params.startFrame : t;
            const double h = params.period * 1e-4;
            const double slope = (swimJointAngle(chain, params, a0, j, tv + h)
                                  - swimJointAngle(chain, params, a0, j, tv - h))
                                 / (2 * h);
            Key key;
            key.frame = t;
            key.value = rest + swimJointAngle(chain, params, a0, j, tv);
            key.interp = Interpolation::Bezier;
            key.handles = HandleType::Aligned;
            // Handles a third of the gap along the exact slope: a cubic Hermite of the wave.
            key.left = Eigen::Vector2d(-step / 3, -slope * step / 3);
            key.right = Eigen::Vector2d(step / 3, slope * step / 3);
            keys.push_back(key);
        }
        Channel channel(rest);
        channel.setKeys(std::move(keys));
        channel.setExtrapolation(Extrapolation::Cycle);
        channels.push_back(std::move(channel));
    }
    return channels;
}

} // namespace nereid
