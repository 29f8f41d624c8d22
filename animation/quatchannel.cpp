#include "animation/quatchannel.h"

#include "animation/keylist.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nereid {

namespace {
// Normalizes, but leaves a quaternion that is already unit to rounding untouched, so that
// normalizing again (as every load does) never changes the stored numbers.
Eigen::Quaterniond unitQuaternion(const Eigen::Quaterniond &q)
{
    if (std::abs(q.squaredNorm() - 1.0) < 1e-15)
        return q;
    return q.normalized();
}
} // namespace

namespace {

using Quat = Eigen::Quaterniond;

constexpr double keyFrameTolerance = 1e-9;

double ratio(double a, double b)
{
    return b > 0 ? a / b : 0.0;
}

// Logarithm of a unit quaternion with w >= 0: axis * half-angle.
Eigen::Vector3d logMap(const Quat &q)
{
    const Eigen::Vector3d v = q.vec();
    const double s = v.norm();
    if (s < 1e-12)
        return v;
    return v * (std::atan2(s, q.w()) / s);
}

// Inverse of logMap(): exp(u) = (cos |u|, sin |u| * u / |u|).
Quat expMap(const Eigen::Vector3d &u)
{
    const double angle = u.norm();
    const double sinc = angle < 1e-12 ? 1.0 : std::sin(angle) / angle;
    return Quat(std::cos(angle), sinc * u.x(), sinc * u.y(), sinc * u.z());
}

// Great-circle interpolation on the unit 3-sphere from a to b, WITHOUT flipping b to the near
// hemisphere: De Casteljau needs the plain geodesic between its control points to stay
// continuous. Callers sign-align key values where the shorter arc is wanted.
Quat greatArc(const Quat &a, const Quat &b, double t)
{
    const Eigen::Vector4d &pa = a.coeffs();
    const double d = pa.dot(b.coeffs());
    Eigen::Vector4d perpendicular = b.coeffs() - d * pa;
    double s = perpendicular.norm();
    if (s < 1e-12) {
        if (d > 0)
            return a;
        // Antipodal: every great circle joins them; take one through an orthogonal point.
        perpendicular = Eigen::Vector4d(-pa.y(), pa.x(), -pa.w(), pa.z());
        s = perpendicular.norm();
    }
    const double angle = std::atan2(s, d) * t;
    Quat result;
    result.coeffs() = std::cos(angle) * pa + (std::sin(angle) / s) * perpendicular;
    return result;
}

} // namespace

bool QuatChannel::Key::operator==(const Key &other) const
{
    return frame == other.frame && value.coeffs() == other.value.coeffs() && interp == other.interp;
}

QuatChannel::QuatChannel() = default;

QuatChannel::QuatChannel(const Eigen::Quaterniond &staticValue)
    : m_staticValue(unitQuaternion(staticValue))
{}

void QuatChannel::setStaticValue(const Eigen::Quaterniond &q)
{
    m_staticValue = unitQuaternion(q);
    m_keys.clear();
    rebuild();
}

void QuatChannel::setKeys(std::vector<Key> keys)
{
    m_keys = std::move(keys);
    for (Key &key : m_keys)
        key.value = unitQuaternion(key.value);
    rebuild();
}

double QuatChannel::localFrame(double frame) const
{
    return extrapolatedFrame(frame, m_keys.front().frame, m_keys.back().frame, m_extrapolation);
}

Eigen::Quaterniond QuatChannel::evaluate(double frame) const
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

    const auto it
        = std::upper_bound(m_keys.begin() + 1, m_keys.end() - 1, f, [](double v, const Key &key) {
              return v < key.frame;
          });
    const std::size_t i = static_cast<std::size_t>(it - m_keys.begin()) - 1;
    const Key &a = m_keys[i];
    const Key &b = m_keys[i + 1];
    const double gap = b.frame - a.frame;
    if (!(gap > 0))
        return a.value;
    const double t = (f - a.frame) / gap;

    const Control &ca = m_controls[i];
    const Control &cb = m_controls[i + 1];
    switch (a.interp) {
    case Interpolation::Constant:
        return a.value;
    case Interpolation::Linear:
        return greatArc(ca.aligned, cb.aligned, t).normalized();
    case Interpolation::CatmullRom:
    case Interpolation::Bezier: {
        const Quat p01 = greatArc(ca.aligned, ca.out, t);
        const Quat p12 = greatArc(ca.out, cb.in, t);
        const Quat p23 = greatArc(cb.in, cb.aligned, t);
        const Quat p012 = greatArc(p01, p12, t);
        const Quat p123 = greatArc(p12, p23, t);
        return greatArc(p012, p123, t).normalized();
    }
    }
    return a.value;
}

int QuatChannel::keyIndexAt(double frame) const
{
    return keylist::indexAt(m_keys, frame, keyFrameTolerance);
}

int QuatChannel::setKey(double frame, const Eigen::Quaterniond &q, Interpolation interp)
{
    int index = keyIndexAt(frame);
    if (index >= 0) {
        m_keys[static_cast<std::size_t>(index)].value = unitQuaternion(q);
    } else {
        index = keylist::insertSorted(m_keys, Key{frame, unitQuaternion(q), interp});
    }
    rebuild();
    return index;
}

void QuatChannel::removeKey(int index)
{
    assert(keylist::isIndex(m_keys, index));
    if (!keylist::isIndex(m_keys, index))
        return;
    if (m_keys.size() == 1)
        m_staticValue = m_keys.front().value;
    m_keys.erase(m_keys.begin() + index);
    rebuild();
}

void QuatChannel::replaceKey(int index, const Key &key)
{
    assert(keylist::isIndex(m_keys, index));
    if (!keylist::isIndex(m_keys, index))
        return;
    m_keys.erase(m_keys.begin() + index);
    Key normalized = key;
    normalized.value = unitQuaternion(normalized.value);
    keylist::insertSorted(m_keys, normalized);
    rebuild();
}

bool QuatChannel::operator==(const QuatChannel &other) const
{
    return m_staticValue.coeffs() == other.m_staticValue.coeffs() && m_keys == other.m_keys
           && m_extrapolation == other.m_extrapolation;
}

void QuatChannel::rebuild()
{
    const std::size_t n = m_keys.size();
    m_controls.assign(n, Control{});
    if (n == 0)
        return;

    // Each key on the hemisphere of its predecessor, so every step takes the shorter arc.
    m_controls[0].aligned = m_keys[0].value;
    for (std::size_t k = 1; k < n; ++k) {
        const Quat &q = m_keys[k].value;
        const bool flip = m_controls[k - 1].aligned.coeffs().dot(q.coeffs()) < 0;
        m_controls[k].aligned.coeffs() = flip ? Eigen::Vector4d(-q.coeffs()) : q.coeffs();
    }

    // steps[k]: the rotation from key k to key k+1 as a body-frame log, which is the same vector
    // seen from either end of the arc.
    std::vector<Eigen::Vector3d> steps(n > 1 ? n - 1 : 0);
    for (std::size_t k = 0; k + 1 < n; ++k)
        steps[k] = logMap(m_controls[k].aligned.conjugate() * m_controls[k + 1].aligned);

    for (std::size_t k = 0; k < n; ++k) {
        Control &c = m_controls[k];
        c.out = c.aligned;
        c.in = c.aligned;
        if (n < 2)
            continue;
        // Catmull-Rom-like angular velocity per frame (as a log, i.e. half-angle per frame):
        // the total rotation over the two neighbouring gaps, one-sided at the ends.
        Eigen::Vector3d omega;
        if (k == 0)
            omega = steps[0] * ratio(1, m_keys[1].frame - m_keys[0].frame);
        else if (k + 1 == n)
            omega = steps[k - 1] * ratio(1, m_keys[k].frame - m_keys[k - 1].frame);
        else
            omega = (steps[k - 1] + steps[k]) * ratio(1, m_keys[k + 1].frame - m_keys[k - 1].frame);
        if (k + 1 < n)
            c.out = c.aligned * expMap(omega * ((m_keys[k + 1].frame - m_keys[k].frame) / 3));
        if (k > 0)
            c.in = c.aligned * expMap(-omega * ((m_keys[k].frame - m_keys[k - 1].frame) / 3));
    }
}

} // namespace nereid
