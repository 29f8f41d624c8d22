#include "animation/channel.h"

#include "animation/curvemath.h"
#include "animation/keylist.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nereid {

namespace {

constexpr double keyFrameTolerance = 1e-9;

// Cubic Hermite on t in [0, 1] with end values p0, p1 and end derivatives d0, d1 (per unit t).
double hermite(double t, double p0, double p1, double d0, double d1)
{
    return hermiteCombine(hermiteBasis(t), p0, p1, d0, d1);
}

// d/dt of hermite().
double hermiteDerivative(double t, double p0, double p1, double d0, double d1)
{
    const double t2 = t * t;
    return (6 * t2 - 6 * t) * p0 + (3 * t2 - 4 * t + 1) * d0 + (-6 * t2 + 6 * t) * p1
           + (3 * t2 - 2 * t) * d1;
}

// Makes a key's left handle point opposite its right one, keeping its length, unless it
// already does (or either handle has zero length, which is collinear with anything).
void alignHandles(Key &key)
{
    const double leftLength = key.left.norm();
    const double rightLength = key.right.norm();
    if (leftLength == 0 || rightLength == 0)
        return;
    const double cross = key.left.x() * key.right.y() - key.left.y() * key.right.x();
    if (key.left.dot(key.right) < 0 && std::abs(cross) <= 1e-9 * leftLength * rightLength)
        return;
    key.left = -key.right * (leftLength / rightLength);
}

} // namespace

Channel::Channel(double staticValue)
    : m_staticValue(staticValue)
{}

void Channel::setStaticValue(double v)
{
    m_staticValue = v;
    m_keys.clear();
}

void Channel::setKeys(std::vector<Key> keys)
{
    m_keys = std::move(keys);
    recomputeHandles();
}

void Channel::clampSegmentHandles(double gap, Eigen::Vector2d &right, Eigen::Vector2d &left)
{
    right.x() = std::max(right.x(), 0.0);
    left.x() = std::min(left.x(), 0.0);
    const double extent = right.x() - left.x();
    if (extent > gap && extent > 0) {
        const double scale = std::max(gap, 0.0) / extent;
        right *= scale;
        left *= scale;
    }
}

double Channel::localFrame(double frame) const
{
    return extrapolatedFrame(frame, m_keys.front().frame, m_keys.back().frame, m_extrapolation);
}

std::size_t Channel::segmentIndex(double frame) const
{
    // Only keys 1 .. n-2 can end the search: frame lies strictly before the last key.
    const auto it = std::upper_bound(m_keys.begin() + 1,
                                     m_keys.end() - 1,
                                     frame,
                                     [](double f, const Key &key) { return f < key.frame; });
    return static_cast<std::size_t>(it - m_keys.begin()) - 1;
}

double Channel::catmullTangent(std::size_t k) const
{
    const std::size_t n = m_keys.size();
    if (n < 2)
        return 0;
    const Key &prev = m_keys[k == 0 ? 0 : k - 1];
    const Key &next = m_keys[k + 1 == n ? k : k + 1];
    return catmullRomTangent(prev.frame, prev.value, next.frame, next.value);
}

double Channel::evaluate(double frame) const
{
    if (m_keys.empty())
        return m_staticValue;
    if (m_keys.size() == 1)
        return m_keys.front().value;

    const double f = localFrame(frame);
    if (f <= m_keys.front().frame)
        return m_keys.front().value;
    if (f >= m_keys.back().frame)
        return m_keys.back().value;

    const std::size_t i = segmentIndex(f);
    const Key &a = m_keys[i];
    const Key &b = m_keys[i + 1];
    const double gap = b.frame - a.frame;
    if (!(gap > 0))
        return a.value;

    switch (a.interp) {
    case Interpolation::Constant:
        return a.value;
    case Interpolation::Linear:
        return (a.value * (b.frame - f) + b.value * (f - a.frame)) / gap;
    case Interpolation::CatmullRom:
        return hermite((f - a.frame) / gap,
                       a.value,
                       b.value,
                       catmullTangent(i) * gap,
                       catmullTangent(i + 1) * gap);
    case Interpolation::Bezier: {
        Eigen::Vector2d right = a.right;
        Eigen::Vector2d left = b.left;
        clampSegmentHandles(gap, right, left);
        const double t = solveBezierParameter(f - a.frame, right.x(), gap + left.x(), gap);
        return bezierValue(t, a.value, a.value + right.y(), b.value + left.y(), b.value);
    }
    }
    return a.value;
}

double Channel::slope(double frame) const
{
    if (m_keys.size() < 2)
        return 0;
    const double first = m_keys.front().frame;
    const double last = m_keys.back().frame;
    if (!(last > first))
        return 0;
    if (m_extrapolation == Extrapolation::Constant && (frame < first || frame >= last))
        return 0;

    const double f = localFrame(frame);
    const std::size_t i = segmentIndex(std::min(f, last));
    const Key &a = m_keys[i];
    const Key &b = m_keys[i + 1];
    const double gap = b.frame - a.frame;
    if (!(gap > 0))
        return 0;

    switch (a.interp) {
    case Interpolation::Constant:
        return 0;
    case Interpolation::Linear:
        return (b.value - a.value) / gap;
    case Interpolation::CatmullRom:
        return hermiteDerivative((f - a.frame) / gap,
                                 a.value,
                                 b.value,
                                 catmullTangent(i) * gap,
                                 catmullTangent(i + 1) * gap)
               / gap;
    case Interpolation::Bezier: {
        Eigen::Vector2d right = a.right;
        Eigen::Vector2d left = b.left;
        clampSegmentHandles(gap, right, left);
        const double x1 = right.x();
        const double x2 = gap + left.x();
        const double t = solveBezierParameter(f - a.frame, x1, x2, gap);
        const double dx = bezierDerivative(t, 0, x1, x2, gap);
        const double dy
            = bezierDerivative(t, a.value, a.value + right.y(), b.value + left.y(), b.value);
        if (dx > 1e-9 * gap)
            return dy / dx;
        // A vertical tangent at this point: report the secant over a tiny step instead.
        const double h = 1e-6 * gap;
        return (evaluate(frame + h) - evaluate(frame)) / h;
    }
    }
    return 0;
}

int Channel::keyIndexAt(double frame) const
{
    return keylist::indexAt(m_keys, frame, keyFrameTolerance);
}

int Channel::setKey(double frame, double value, Interpolation interp)
{
    int index = keyIndexAt(frame);
    if (index >= 0) {
        m_keys[static_cast<std::size_t>(index)].value = value;
    } else {
        Key key;
        key.frame = frame;
        key.value = value;
        key.interp = interp;
        key.handles = HandleType::AutoClamped;
        index = keylist::insertSorted(m_keys, key);
    }
    recomputeHandles();
    return index;
}

void Channel::removeKey(int index)
{
    assert(keylist::isIndex(m_keys, index));
    if (!keylist::isIndex(m_keys, index))
        return;
    if (m_keys.size() == 1)
        m_staticValue = m_keys.front().value;
    m_keys.erase(m_keys.begin() + index);
    recomputeHandles();
}

void Channel::replaceKey(int index, const Key &key)
{
    assert(keylist::isIndex(m_keys, index));
    if (!keylist::isIndex(m_keys, index))
        return;
    m_keys.erase(m_keys.begin() + index);
    keylist::insertSorted(m_keys, key);
    recomputeHandles();
}

void Channel::scaleValues(double factor)
{
    m_staticValue *= factor;
    for (Key &key : m_keys) {
        key.value *= factor;
        key.left.y() *= factor;
        key.right.y() *= factor;
    }
    recomputeHandles();
}

void Channel::offsetValues(double delta)
{
    m_staticValue += delta;
    for (Key &key : m_keys)
        key.value += delta;
    recomputeHandles();
}

bool Channel::operator==(const Channel &other) const
{
    return m_staticValue == other.m_staticValue && m_keys == other.m_keys
           && m_extrapolation == other.m_extrapolation;
}

void Channel::recomputeHandles()
{
    const std::size_t n = m_keys.size();
    for (std::size_t k = 0; k < n; ++k) {
        Key &key = m_keys[k];
        const Key *prev = k > 0 ? &m_keys[k - 1] : nullptr;
        const Key *next = k + 1 < n ? &m_keys[k + 1] : nullptr;
        const Eigen::Vector2d point(key.frame, key.value);

        switch (key.handles) {
        case HandleType::Free:
            break;
        case HandleType::Aligned:
            alignHandles(key);
            break;
        case HandleType::Vector:
            if (prev)
                key.left = (Eigen::Vector2d(prev->frame, prev->value) - point) / 3;
            if (next)
                key.right = (Eigen::Vector2d(next->frame, next->value) - point) / 3;
            // A side without a neighbour mirrors the other side (or is a flat frame).
            if (!prev)
                key.left = next ? Eigen::Vector2d(-key.right) : Eigen::Vector2d(-1, 0);
            if (!next)
                key.right = prev ? Eigen::Vector2d(-key.left) : Eigen::Vector2d(1, 0);
            break;
        case HandleType::Auto:
        case HandleType::AutoClamped: {
            double m = catmullTangent(k);
            const double gapLeft = prev ? key.frame - prev->frame : 0;
            const double gapRight = next ? next->frame - key.frame : 0;
            if (key.handles == HandleType::AutoClamped) {
                // An end key has a single neighbour, so it is an extremum as well.
                if (!prev || !next || (key.value >= prev->value && key.value >= next->value)
                    || (key.value <= prev->value && key.value <= next->value)) {
                    m = 0;
                } else {
                    // Keep both handle values between the neighbouring key values: the control
                    // polygon then stays inside them and the curve cannot overshoot.
                    double limit = std::abs(m);
                    if (gapRight > 0)
                        limit = std::min(limit, 3 * std::abs(next->value - key.value) / gapRight);
                    if (gapLeft > 0)
                        limit = std::min(limit, 3 * std::abs(key.value - prev->value) / gapLeft);
                    m = std::copysign(limit, m);
                }
            }
            const double lengthLeft = prev ? gapLeft / 3 : (next ? gapRight / 3 : 1.0);
            const double lengthRight = next ? gapRight / 3 : (prev ? gapLeft / 3 : 1.0);
            key.left = Eigen::Vector2d(-lengthLeft, -m * lengthLeft);
            key.right = Eigen::Vector2d(lengthRight, m * lengthRight);
            break;
        }
        }
    }
}

} // namespace nereid
