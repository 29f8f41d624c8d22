#pragma once

#include "animation/channel.h"

#include <optional>
#include <string_view>
#include <vector>

namespace nereid {

// The swim-cycle generator: keys for the joint angles of a chain after the travelling-wave body
// model θ(s, t) = A(s) · sin(2π (t/T − s/λ)), s in body lengths from the head, t in frames.
// θ is the body's bending per body length (curvature), so a joint turns by θ times the length of
// the segment it turns: a chain bends the same whatever its number of balls, and short tail
// segments do not each take the whole wave (which, with λ near one body length, made the turns
// cancel along the body and drove the calibrated angles past 60°).
// Pure functions over plain values; model/swimedit.h applies them to a chain of a graph.

/// The presets: eel, fish, tuna, an octopus arm (a bend travelling base to tip) and a
/// jellyfish bell (a radial pulse with a rest after the expansion; no travelling wave).
enum class SwimStyle { Anguilliform, Carangiform, Thunniform, OctopusArm, JellyfishBell };

/// Names on the command line: "anguilliform", "carangiform", "thunniform", "octopus-arm",
/// "jellyfish-bell".
const char *swimStyleName(SwimStyle style);
std::optional<SwimStyle> swimStyleFromName(std::string_view name);

/// The chain the wave runs along: for each keyed joint its arc position s (body lengths from
/// the chain's base, increasing, in [0, 1)) and the length of the segment it turns (body lengths).
struct SwimChain
{
    std::vector<double> jointPositions;
    std::vector<double> segmentLengths;
};

struct SwimParameters
{
    SwimStyle style = SwimStyle::Carangiform;
    double startFrame = 0;
    double period = 24;         ///< T, frames per cycle
    double tailAmplitude = 0.2; ///< peak sideways excursion of the tip, body lengths
    double wavelength = 0;      ///< λ in body lengths; 0: the style's preset
    int keysPerCycle = 8;       ///< keys per cycle (the last key repeats the first)
};

/// The style's preset wavelength λ (body lengths): eel 0.65, fish 1.0, tuna 1.3, arm 1.0.
double presetWavelength(SwimStyle style);
/// The preset's parameters for \a style (wavelength, tail amplitude, keys per cycle); the
/// period and start frame keep their defaults, as they depend on the document.
SwimParameters swimPreset(SwimStyle style);
/// The amplitude envelope A(s)/A(1) of a style, in [0, 1], for s in [0, 1] head to tail.
double swimEnvelope(SwimStyle style, double s);
/// The temporal shape of one cycle at phase u in [0, 1): sin(2π u) for the waves; for the bell
/// a pulse (contract, expand, rest) from 0 to 1 and back, with zero slope at the seam.
double swimPulse(SwimStyle style, double u);

/// The wave θ (degrees per body length) at arc position \a s and frame \a t for peak amplitude
/// \a a0 (at the tail): a0 · A(s) · shape(t/T − s/λ) (the bell has no travelling term).
double swimAngle(const SwimParameters &params, double a0, double s, double t);
/// The angle (degrees) joint \a joint of \a chain turns at frame \a t: the wave at the joint
/// times the length of the segment it turns.
double swimJointAngle(
    const SwimChain &chain, const SwimParameters &params, double a0, std::size_t joint, double t);

/// The amplitude a0 (degrees per body length) that makes the peak sideways excursion of the rear
/// half of the planar chain (head held fixed) equal params.tailAmplitude body lengths, keeping
/// every joint's turn within 90°.
double calibrateSwimAmplitude(const SwimChain &chain, const SwimParameters &params);

/// The period in frames for a swimming speed (body lengths per second) and Strouhal number
/// St = f · A / U with A the tail's peak-to-peak excursion (2 · tailAmplitude).
double periodFromStrouhal(double strouhal, double speed, double tailAmplitude, double fps);

/// One cyclic channel per joint: keysPerCycle + 1 Bézier keys over one period starting at
/// startFrame, each holding rest + swimJointAngle, with aligned handles along the wave's exact slope
/// (so value and slope join at the seam), extrapolation cycle.
std::vector<Channel> swimCycleChannels(const SwimChain &chain,
                                       const SwimParameters &params,
                                       const std::vector<double> &restValues);

} // namespace nereid
