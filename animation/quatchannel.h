#pragma once

#include "animation/key.h"

#include <Eigen/Geometry>

#include <vector>

namespace nereid {

// A rotation channel (the rotation of a root): a static unit quaternion or keyframes.
// Linear keys slerp along the shorter arc; catmull-rom and bezier keys follow a C1 spherical
// cubic through the keys, smooth with respect to the frame even for uneven key spacing.
class QuatChannel
{
public:
    QuatChannel(); // static identity
    explicit QuatChannel(const Eigen::Quaterniond &staticValue);

    // True when the channel has at least one key.
    bool isAnimated() const { return !m_keys.empty(); }

    // The rotation of a channel without keys (normalized). setStaticValue() drops all keys.
    Eigen::Quaterniond staticValue() const { return m_staticValue; }
    void setStaticValue(const Eigen::Quaterniond &q);

    // One keyframe; interp shapes the segment to the next key.
    struct Key
    {
        double frame = 0;
        Eigen::Quaterniond value = Eigen::Quaterniond::Identity();
        Interpolation interp = Interpolation::Linear;
        bool operator==(const Key &other) const;
    };

    const std::vector<Key> &keys() const { return m_keys; }
    // Precondition: sorted by frame with distinct frames. Normalizes the values.
    void setKeys(std::vector<Key> keys);

    Extrapolation extrapolation() const { return m_extrapolation; }
    void setExtrapolation(Extrapolation e) { m_extrapolation = e; }

    // The normalized rotation at a frame, O(log keys); the static value when not animated.
    Eigen::Quaterniond evaluate(double frame) const;

    // Inserts a key, or sets the value of the key already at that frame (which keeps its
    // interpolation). Returns the key's index.
    int setKey(double frame,
               const Eigen::Quaterniond &q,
               Interpolation interp = Interpolation::Linear);
    // Removes a key; removing the last key leaves a static channel holding that key's value.
    void removeKey(int index);
    // Replaces a key, possibly moving it in time; re-sorts (the caller keeps frames distinct).
    void replaceKey(int index, const Key &key);
    // Index of the key at that frame (within 1e-9 frames), or -1.
    int keyIndexAt(double frame) const;

    // Compares static value, keys and extrapolation.
    bool operator==(const QuatChannel &other) const;

private:
    // Derived from m_keys whenever they change (never from a const function): each key's value
    // sign-aligned with its predecessor, and the inner control points of the spline segments.
    struct Control
    {
        Eigen::Quaterniond aligned = Eigen::Quaterniond::Identity();
        Eigen::Quaterniond out = Eigen::Quaterniond::Identity(); // 2nd control point, segment after
        Eigen::Quaterniond in = Eigen::Quaterniond::Identity(); // 3rd control point, segment before
    };

    void rebuild();
    double localFrame(double frame) const;

    Eigen::Quaterniond m_staticValue = Eigen::Quaterniond::Identity();
    std::vector<Key> m_keys;
    std::vector<Control> m_controls;
    Extrapolation m_extrapolation = Extrapolation::Constant;
};

} // namespace nereid
