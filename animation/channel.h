#pragma once

#include "animation/key.h"

#include <vector>

namespace nereid {

// A scalar degree of freedom: either a static value or keyframes with an extrapolation mode.
// Evaluation is const and allocation free, so one Channel may be read from several threads.
class Channel
{
public:
    Channel() = default; // static 0
    explicit Channel(double staticValue);

    // True when the channel has at least one key.
    bool isAnimated() const { return !m_keys.empty(); }

    // The value of a channel without keys. setStaticValue() drops all keys.
    double staticValue() const { return m_staticValue; }
    void setStaticValue(double v);

    const std::vector<Key> &keys() const { return m_keys; }
    // Precondition: sorted by frame with distinct frames (the loader validates). Recomputes the
    // auto, auto-clamped and vector handles and makes aligned handles collinear.
    void setKeys(std::vector<Key> keys);

    Extrapolation extrapolation() const { return m_extrapolation; }
    void setExtrapolation(Extrapolation e) { m_extrapolation = e; }

    // The value at a frame, O(log keys); the static value when not animated.
    double evaluate(double frame) const;
    // d value / d frame at a frame (the right-hand derivative at a key).
    double slope(double frame) const;

    // Inserts a key, or sets the value of the key already at that frame (which keeps its
    // interpolation and handle type). New keys get auto-clamped handles. Returns the key's index.
    int setKey(double frame, double value, Interpolation interp = Interpolation::Bezier);
    // Removes a key; removing the last key leaves a static channel holding that key's value.
    void removeKey(int index);
    // Replaces a key, possibly moving it in time; re-sorts (the caller keeps frames distinct).
    void replaceKey(int index, const Key &key);
    // Index of the key at that frame (within 1e-9 frames), or -1.
    int keyIndexAt(double frame) const;

    // Multiplies every value and handle dvalue (or the static value) by a factor.
    void scaleValues(double factor);
    // Adds delta to every value (or to the static value).
    void offsetValues(double delta);

    // Compares static value, keys and extrapolation.
    bool operator==(const Channel &other) const;

    // Turns a segment's stored handles (right of its first key, left of its second) into the
    // ones evaluation uses: handle frames clamped into [0, gap] and, when together they span more
    // than the gap, both scaled down so the curve stays a function of the frame.
    static void clampSegmentHandles(double gap, Eigen::Vector2d &right, Eigen::Vector2d &left);

private:
    void recomputeHandles();
    // Maps a frame into [first, last] according to the extrapolation mode.
    double localFrame(double frame) const;
    // Index of the segment [i, i+1] holding a frame strictly inside the key range.
    std::size_t segmentIndex(double frame) const;
    // Catmull-Rom tangent at key k (one-sided at the ends).
    double catmullTangent(std::size_t k) const;

    double m_staticValue = 0;
    std::vector<Key> m_keys;
    Extrapolation m_extrapolation = Extrapolation::Constant;
};

} // namespace nereid
