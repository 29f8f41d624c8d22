// Reading and validating `.nereid` documents (spec section 3).
#include "model/documentio.h"

#include "model/jsonparser.h"

#include <QFile>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

namespace nereid {

namespace {

/// Thrown inside the reader only; becomes LoadResult::error.
struct InvalidDocument
{
    QString message;
};

/// Where in the document a value is, e.g. `balls[3].parents[1]`. Built as a chain on the
/// stack and spelled out only for an error, since loading visits millions of values.
class Path
{
public:
    Path(QString root = {}) // implicit: a literal names a top-level member
        : m_root(std::move(root))
    {}
    Path(const Path *parent, const char *name, qsizetype index)
        : m_parent(parent)
        , m_name(name)
        , m_index(index)
    {}

    QString toString() const
    {
        if (!m_parent)
            return m_root;
        const QString base = m_parent->toString();
        if (m_name) {
            const QString name = QString::fromLatin1(m_name);
            return base.isEmpty() ? name : base + QLatin1Char('.') + name;
        }
        return base + QStringLiteral("[%1]").arg(m_index);
    }

private:
    QString m_root;
    const Path *m_parent = nullptr;
    const char *m_name = nullptr;
    qsizetype m_index = -1;
};

[[noreturn]] void fail(const Path &where, const QString &what)
{
    const QString path = where.toString();
    throw InvalidDocument{path.isEmpty() ? what : path + QStringLiteral(": ") + what};
}

Path member(const Path &path, const char *name)
{
    return Path(&path, name, -1);
}

Path element(const Path &path, qsizetype index)
{
    return Path(&path, nullptr, index);
}

QString typeName(const JsonValue &value)
{
    switch (value.type()) {
    case JsonValue::Type::Null:
        return QStringLiteral("null");
    case JsonValue::Type::Bool:
        return QStringLiteral("a boolean");
    case JsonValue::Type::Number:
        return QStringLiteral("a number");
    case JsonValue::Type::String:
        return QStringLiteral("a string");
    case JsonValue::Type::Array:
        return QStringLiteral("an array");
    case JsonValue::Type::Object:
        return QStringLiteral("an object");
    }
    return QStringLiteral("nothing");
}

[[noreturn]] void wrongType(const Path &path, const JsonValue &value, const char *expected)
{
    fail(path,
         QStringLiteral("expected %1, found %2")
             .arg(QString::fromLatin1(expected), typeName(value)));
}

double number(const Path &path, const JsonValue &value)
{
    if (!value.isDouble())
        wrongType(path, value, "a number");
    const double result = value.toDouble();
    if (!std::isfinite(result))
        fail(path, QStringLiteral("not a finite number"));
    return result;
}

int wholeNumber(const Path &path, const JsonValue &value, int minimum)
{
    const double result = number(path, value);
    if (result != std::floor(result) || result < minimum || result > 2147483647.0)
        fail(path,
             QStringLiteral("expected a whole number ≥ %1, found %2").arg(minimum).arg(result));
    return static_cast<int>(result);
}

JsonValue array(const Path &path, const JsonValue &value)
{
    if (!value.isArray())
        wrongType(path, value, "an array");
    return value;
}

JsonValue object(const Path &path, const JsonValue &value)
{
    if (!value.isObject())
        wrongType(path, value, "an object");
    return value;
}

QString string(const Path &path, const JsonValue &value)
{
    if (!value.isString())
        wrongType(path, value, "a string");
    return value.toString();
}

/// A string member's UTF-8 bytes (no copy); refuses a non-string like string() does.
std::string_view utf8String(const Path &path, const JsonValue &value)
{
    if (!value.isString())
        wrongType(path, value, "a string");
    return value.utf8();
}

QString fromUtf8(std::string_view bytes)
{
    return QString::fromUtf8(bytes.data(), qsizetype(bytes.size()));
}

Eigen::Vector2d handle(const Path &path, const JsonValue &value)
{
    const JsonValue &pair = array(path, value);
    if (pair.size() != 2)
        fail(path,
             QStringLiteral("a handle is [dframe, dvalue], found %1 numbers").arg(pair.size()));
    return {number(element(path, 0), pair[0]), number(element(path, 1), pair[1])};
}

/// The members of one key, gathered in one pass (a repeated member: the last one counts).
struct KeyMembers
{
    JsonValue frame, value, interp, handles, left, right;

    explicit KeyMembers(const JsonValue &key)
    {
        for (const JsonValue::Member m : key.members()) {
            const std::string_view name = m.name;
            if (name == "frame")
                frame = m.value;
            else if (name == "value")
                value = m.value;
            else if (name == "interp")
                interp = m.value;
            else if (name == "handles")
                handles = m.value;
            else if (name == "left")
                left = m.value;
            else if (name == "right")
                right = m.value;
        }
    }
};

/// Reads the "keys" and "extrapolation" of an animated channel into keys with everything but
/// the value; \a readValue(path, json) reads each key's value (in file order, between the frame
/// and the interpolation, so errors are reported in the same order as the members are checked)
/// and returns what goes into Key::value.
template<typename ReadValue>
std::vector<Key> readKeys(const Path &path,
                          const JsonValue &channel,
                          Extrapolation *extrapolation,
                          const ReadValue &readValue)
{
    const Path keysPath = member(path, "keys");
    JsonValue keysValue, extrapolationValue;
    for (const JsonValue::Member m : channel.members()) {
        if (m.name == "keys")
            keysValue = m.value;
        else if (m.name == "extrapolation")
            extrapolationValue = m.value;
    }
    if (!keysValue.exists())
        fail(path, QStringLiteral("an animated channel needs \"keys\""));
    const JsonValue &keys = array(keysPath, keysValue);
    if (keys.isEmpty())
        fail(keysPath, QStringLiteral("an animated channel needs at least one key"));
    *extrapolation = Extrapolation::Constant;
    if (extrapolationValue.exists()) {
        const Path extrapolationPath = member(path, "extrapolation");
        const std::string_view name = utf8String(extrapolationPath, extrapolationValue);
        const auto parsed = extrapolationFromName(name);
        if (!parsed)
            fail(extrapolationPath,
                 QStringLiteral("unknown extrapolation \"%1\" (use \"constant\" or \"cycle\")")
                     .arg(fromUtf8(name)));
        *extrapolation = *parsed;
    }
    std::vector<Key> result;
    result.reserve(static_cast<std::size_t>(keys.size()));
    for (qsizetype i = 0; i < keys.size(); ++i) {
        const Path keyPath = element(keysPath, i);
        const KeyMembers members(object(keyPath, keys[i]));
        Key key;
        if (!members.frame.exists())
            fail(keyPath, QStringLiteral("a key needs a \"frame\""));
        key.frame = number(member(keyPath, "frame"), members.frame);
        if (!result.empty() && !(key.frame > result.back().frame))
            fail(member(keyPath, "frame"),
                 QStringLiteral("keys must be in increasing frame order, with distinct frames "
                                "(%1 after %2)")
                     .arg(key.frame)
                     .arg(result.back().frame));
        if (!members.value.exists())
            fail(keyPath, QStringLiteral("a key needs a \"value\""));
        key.value = readValue(member(keyPath, "value"), members.value);
        if (members.interp.exists()) {
            const Path interpPath = member(keyPath, "interp");
            const std::string_view name = utf8String(interpPath, members.interp);
            const auto parsed = interpolationFromName(name);
            if (!parsed)
                fail(interpPath,
                     QStringLiteral("unknown interpolation \"%1\" (use constant, "
                                    "linear, catmull-rom or bezier)")
                         .arg(fromUtf8(name)));
            key.interp = *parsed;
        }
        if (members.handles.exists()) {
            const Path handlesPath = member(keyPath, "handles");
            const std::string_view name = utf8String(handlesPath, members.handles);
            const auto parsed = handleTypeFromName(name);
            if (!parsed)
                fail(handlesPath,
                     QStringLiteral("unknown handle type \"%1\" (use auto-clamped, "
                                    "auto, vector, aligned or free)")
                         .arg(fromUtf8(name)));
            key.handles = *parsed;
        }
        if (members.left.exists())
            key.left = handle(member(keyPath, "left"), members.left);
        if (members.right.exists())
            key.right = handle(member(keyPath, "right"), members.right);
        result.push_back(key);
    }
    return result;
}

Channel readScalarChannel(const Path &path, const JsonValue &value)
{
    if (value.isDouble())
        return Channel(number(path, value));
    if (!value.isObject())
        wrongType(path, value, "a number or an animated channel object");
    Extrapolation extrapolation;
    std::vector<Key> keys = readKeys(path, value, &extrapolation, number);
    Channel channel;
    channel.setKeys(std::move(keys));
    channel.setExtrapolation(extrapolation);
    return channel;
}

Eigen::Quaterniond quaternion(const Path &path, const JsonValue &value)
{
    const JsonValue &parts = array(path, value);
    if (parts.size() != 4)
        fail(path,
             QStringLiteral("a rotation is [w, x, y, z], found %1 numbers").arg(parts.size()));
    Eigen::Quaterniond q(number(element(path, 0), parts[0]),
                         number(element(path, 1), parts[1]),
                         number(element(path, 2), parts[2]),
                         number(element(path, 3), parts[3]));
    if (!(q.norm() > 1e-12) || !std::isfinite(q.norm()))
        fail(path, QStringLiteral("a rotation quaternion must not be zero"));
    return q; // QuatChannel normalizes
}

QuatChannel readRotation(const Path &path, const JsonValue &value)
{
    if (value.isArray())
        return QuatChannel(quaternion(path, value));
    if (!value.isObject())
        wrongType(path, value, "[w, x, y, z] or an animated channel object");
    std::vector<Eigen::Quaterniond> values;
    Extrapolation extrapolation;
    const std::vector<Key> common
        = readKeys(path, value, &extrapolation, [&](const Path &p, const JsonValue &v) {
              values.push_back(quaternion(p, v));
              return 0.0;
          });
    std::vector<QuatChannel::Key> keys(common.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        keys[i].frame = common[i].frame;
        keys[i].value = values[i];
        keys[i].interp = common[i].interp;
    }
    QuatChannel channel;
    channel.setKeys(std::move(keys));
    channel.setExtrapolation(extrapolation);
    return channel;
}

/// A translation is [x, y, z] of numbers or channels, or one channel whose key values are
/// [x, y, z] (split into three channels with the same keys).
std::array<Channel, 3> readTranslation(const Path &path, const JsonValue &value)
{
    std::array<Channel, 3> result;
    if (value.isArray()) {
        const JsonValue &parts = value;
        if (parts.size() != 3)
            fail(path,
                 QStringLiteral("a translation is [x, y, z], found %1 elements").arg(parts.size()));
        for (int axis = 0; axis < 3; ++axis)
            result[axis] = readScalarChannel(element(path, axis), parts[axis]);
        return result;
    }
    if (!value.isObject())
        wrongType(path, value, "[x, y, z] or an animated channel object");
    std::vector<Eigen::Vector3d> values;
    Extrapolation extrapolation;
    const std::vector<Key> common
        = readKeys(path, value, &extrapolation, [&](const Path &p, const JsonValue &v) {
              const JsonValue &parts = array(p, v);
              if (parts.size() != 3)
                  fail(p, QStringLiteral("a translation key value is [x, y, z]"));
              values.emplace_back(number(element(p, 0), parts[0]),
                                  number(element(p, 1), parts[1]),
                                  number(element(p, 2), parts[2]));
              return 0.0;
          });
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<Key> keys(common.size());
        for (std::size_t i = 0; i < keys.size(); ++i) {
            keys[i].frame = common[i].frame;
            keys[i].value = values[i][axis];
            keys[i].interp = common[i].interp;
            keys[i].handles = common[i].handles;
        }
        result[axis].setKeys(std::move(keys));
        result[axis].setExtrapolation(extrapolation);
    }
    return result;
}

void requirePositive(const Path &path, const Channel &radius)
{
    if (!radius.isAnimated()) {
        if (!(radius.staticValue() > 0))
            fail(path,
                 QStringLiteral("a radius must be greater than 0, found %1")
                     .arg(radius.staticValue()));
        return;
    }
    const std::vector<Key> &keys = radius.keys();
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!(keys[i].value > 0))
            fail(member(element(member(path, "keys"), static_cast<qsizetype>(i)), "value"),
                 QStringLiteral("a radius must be greater than 0, found %1").arg(keys[i].value));
    }
}

/// The members of a ball, gathered in one pass (a repeated member: the last one counts).
struct BallMembers
{
    JsonValue id, name, parents, radius, translation, rotation, theta1, theta2, phi, side;
    bool hasUnknown = false;

    explicit BallMembers(const JsonValue &object)
    {
        for (const JsonValue::Member m : object.members()) {
            if (JsonValue *known = find(m.name))
                *known = m.value;
            else
                hasUnknown = true;
        }
    }

    JsonValue *find(std::string_view member)
    {
        switch (member.size()) {
        case 2:
            return member == "id" ? &id : nullptr;
        case 3:
            return member == "phi" ? &phi : nullptr;
        case 4:
            return member == "name" ? &name : member == "side" ? &side : nullptr;
        case 6:
            if (member == "radius")
                return &radius;
            if (member == "theta1")
                return &theta1;
            return member == "theta2" ? &theta2 : nullptr;
        case 7:
            return member == "parents" ? &parents : nullptr;
        case 8:
            return member == "rotation" ? &rotation : nullptr;
        case 11:
            return member == "translation" ? &translation : nullptr;
        default:
            return nullptr;
        }
    }
};

Ball readBall(const Path &path, const JsonValue &value)
{
    const JsonValue &object = nereid::object(path, value);
    BallMembers members(object);
    Ball ball;
    if (!members.id.exists())
        fail(path, QStringLiteral("every ball needs an \"id\""));
    ball.id = wholeNumber(member(path, "id"), members.id, 0);
    if (members.name.exists())
        ball.name = string(member(path, "name"), members.name);
    if (members.parents.exists()) {
        const Path parentsPath = member(path, "parents");
        const JsonValue &parents = array(parentsPath, members.parents);
        if (parents.size() > 3)
            fail(parentsPath,
                 QStringLiteral("a ball has at most 3 parents, found %1").arg(parents.size()));
        ball.parents.reserve(static_cast<std::size_t>(parents.size()));
        for (qsizetype i = 0; i < parents.size(); ++i)
            ball.parents.push_back(wholeNumber(element(parentsPath, i), parents[i], 0));
    }
    if (!members.radius.exists())
        fail(path, QStringLiteral("every ball needs a \"radius\""));
    ball.radius = readScalarChannel(member(path, "radius"), members.radius);
    requirePositive(member(path, "radius"), ball.radius);

    const BallKind kind = ball.kind();
    auto belongs = [&](const JsonValue &dof, const char *name, Dof which) {
        if (!dof.exists())
            return false;
        if (!dofBelongsTo(which, kind))
            fail(member(path, name),
                 QStringLiteral("a %1 has no %2 (it has %3 parents)")
                     .arg(kindName(kind), QString::fromLatin1(name))
                     .arg(ball.parents.size()));
        return true;
    };
    if (belongs(members.translation, "translation", Dof::TranslationX))
        ball.translation = readTranslation(member(path, "translation"), members.translation);
    if (belongs(members.rotation, "rotation", Dof::Rotation))
        ball.rotation = readRotation(member(path, "rotation"), members.rotation);
    if (belongs(members.theta1, "theta1", Dof::Theta1))
        ball.theta1 = readScalarChannel(member(path, "theta1"), members.theta1);
    if (belongs(members.theta2, "theta2", Dof::Theta2))
        ball.theta2 = readScalarChannel(member(path, "theta2"), members.theta2);
    if (belongs(members.phi, "phi", Dof::Phi))
        ball.phi = readScalarChannel(member(path, "phi"), members.phi);
    if (members.side.exists()) {
        const Path sidePath = member(path, "side");
        if (kind != BallKind::Ball3)
            fail(sidePath,
                 QStringLiteral("a %1 has no side (only a Ball3 has one)").arg(kindName(kind)));
        const double side = number(sidePath, members.side);
        if (side != 1 && side != -1)
            fail(sidePath, QStringLiteral("side must be 1 or -1, found %1").arg(side));
        ball.side = static_cast<int>(side);
    }
    if (members.hasUnknown) {
        for (const JsonValue::Member m : object.members()) {
            if (!members.find(m.name))
                ball.unknownMembers.insert(m.key(), m.value.toQJsonValue());
        }
    }
    return ball;
}

/// Index of the ball with an id: a flat table when ids are dense enough (they usually are),
/// else a hash map. Ids are ≥ 0 (the reader checked).
class IdIndex
{
public:
    explicit IdIndex(const std::vector<Ball> &balls)
    {
        int maxId = -1;
        for (const Ball &ball : balls)
            maxId = std::max(maxId, ball.id);
        if (static_cast<std::size_t>(maxId) < 8 * balls.size() + 1024)
            m_dense.assign(static_cast<std::size_t>(maxId) + 1, kNone);
        else
            m_sparse.reserve(balls.size());
    }

    /// Records \a index for \a id; returns the index that already had it, or kNone.
    std::size_t insert(int id, std::size_t index)
    {
        if (!m_dense.empty()) {
            std::size_t &entry = m_dense[static_cast<std::size_t>(id)];
            if (entry != kNone)
                return entry;
            entry = index;
            return kNone;
        }
        const auto [it, inserted] = m_sparse.emplace(id, index);
        return inserted ? kNone : it->second;
    }

    /// The index of \a id, or kNone.
    std::size_t find(int id) const
    {
        if (!m_dense.empty())
            return static_cast<std::size_t>(id) < m_dense.size()
                       ? m_dense[static_cast<std::size_t>(id)]
                       : kNone;
        const auto it = m_sparse.find(id);
        return it == m_sparse.end() ? kNone : it->second;
    }

    static constexpr std::size_t kNone = std::size_t(-1);

private:
    std::vector<std::size_t> m_dense;
    std::unordered_map<int, std::size_t> m_sparse;
};

/// Checks ids and parent references, and that the parent graph has no cycle.
void checkReferences(const std::vector<Ball> &balls)
{
    IdIndex indexOfId(balls);
    for (std::size_t i = 0; i < balls.size(); ++i) {
        const std::size_t other = indexOfId.insert(balls[i].id, i);
        if (other != IdIndex::kNone)
            fail(QStringLiteral("balls[%1].id").arg(i),
                 QStringLiteral("id %1 is already used by balls[%2]").arg(balls[i].id).arg(other));
    }
    // Parent indices, flat: parentIndex[parentStart[i] ..] for ball i.
    std::vector<std::size_t> parentStart(balls.size() + 1, 0);
    std::vector<std::size_t> parentIndex;
    parentIndex.reserve(balls.size() * 2);
    for (std::size_t i = 0; i < balls.size(); ++i) {
        const std::vector<int> &parents = balls[i].parents;
        for (std::size_t p = 0; p < parents.size(); ++p) {
            const auto path = [&] { return QStringLiteral("balls[%1].parents[%2]").arg(i).arg(p); };
            const std::size_t parent = indexOfId.find(parents[p]);
            if (parent == IdIndex::kNone)
                fail(path(), QStringLiteral("no ball has id %1").arg(parents[p]));
            if (parents[p] == balls[i].id)
                fail(path(), QStringLiteral("ball %1 cannot be its own parent").arg(parents[p]));
            for (std::size_t q = 0; q < p; ++q) {
                if (parents[q] == parents[p])
                    fail(path(),
                         QStringLiteral("ball %1 is already listed as parents[%2]")
                             .arg(parents[p])
                             .arg(q));
            }
            parentIndex.push_back(parent);
        }
        parentStart[i + 1] = parentIndex.size();
    }
    // Kahn's algorithm; whatever is left over lies on or below a cycle (whichever order the
    // ready balls are taken in). Dependents in one flat array, grouped by parent.
    std::vector<int> pending(balls.size(), 0);
    std::vector<std::size_t> dependentStart(balls.size() + 1, 0);
    for (std::size_t i = 0; i < balls.size(); ++i) {
        pending[i] = static_cast<int>(parentStart[i + 1] - parentStart[i]);
        for (std::size_t k = parentStart[i]; k < parentStart[i + 1]; ++k)
            ++dependentStart[parentIndex[k] + 1];
    }
    for (std::size_t i = 0; i < balls.size(); ++i)
        dependentStart[i + 1] += dependentStart[i];
    std::vector<std::size_t> dependents(parentIndex.size());
    {
        std::vector<std::size_t> fill(dependentStart.begin(), dependentStart.end() - 1);
        for (std::size_t i = 0; i < balls.size(); ++i) {
            for (std::size_t k = parentStart[i]; k < parentStart[i + 1]; ++k)
                dependents[fill[parentIndex[k]]++] = i;
        }
    }
    std::vector<std::size_t> ready;
    for (std::size_t i = 0; i < balls.size(); ++i) {
        if (pending[i] == 0)
            ready.push_back(i);
    }
    std::size_t done = 0;
    while (!ready.empty()) {
        const std::size_t i = ready.back();
        ready.pop_back();
        ++done;
        for (std::size_t k = dependentStart[i]; k < dependentStart[i + 1]; ++k) {
            if (--pending[dependents[k]] == 0)
                ready.push_back(dependents[k]);
        }
    }
    if (done == balls.size())
        return;
    // Walk parents from a leftover ball until one repeats: that is the cycle.
    std::size_t start = 0;
    while (pending[start] == 0)
        ++start;
    std::vector<std::size_t> walk;
    std::unordered_map<std::size_t, std::size_t> seenAt;
    std::size_t current = start;
    while (!seenAt.count(current)) {
        seenAt.emplace(current, walk.size());
        walk.push_back(current);
        for (int parent : balls[current].parents) {
            const std::size_t p = indexOfId.find(parent);
            if (pending[p] != 0) {
                current = p;
                break;
            }
        }
    }
    QStringList ids;
    for (std::size_t k = seenAt[current]; k < walk.size(); ++k)
        ids << QString::number(balls[walk[k]].id);
    ids << QString::number(balls[current].id);
    fail(QStringLiteral("balls[%1].parents").arg(current),
         QStringLiteral("the parents form a cycle: %1").arg(ids.join(QStringLiteral(" → "))));
}

DocumentData readDocument(const QByteArray &json)
{
    QString syntaxError;
    const std::optional<JsonTree> parsed = parseJson(json, &syntaxError);
    if (!parsed)
        throw InvalidDocument{syntaxError};
    const JsonValue root = parsed->root();
    if (!root.isObject())
        fail(QString(), QStringLiteral("a document is a JSON object"));

    if (!root.contains(QLatin1String("format")))
        fail(QStringLiteral("format"),
             QStringLiteral("missing: a Nereid document has "
                            "\"format\": \"nereid\""));
    const QString format = string(QStringLiteral("format"), root.value(QLatin1String("format")));
    if (format != QLatin1String("nereid"))
        fail(QStringLiteral("format"),
             QStringLiteral("expected \"nereid\", found \"%1\"").arg(format));
    if (!root.contains(QLatin1String("version")))
        fail(QStringLiteral("version"), QStringLiteral("missing"));
    const int version
        = wholeNumber(QStringLiteral("version"), root.value(QLatin1String("version")), 1);
    if (version > kFormatVersion)
        fail(QStringLiteral("version"),
             QStringLiteral("version %1 is newer than this program reads (%2): update Nereid")
                 .arg(version)
                 .arg(kFormatVersion));

    DocumentData document;
    if (root.contains(QLatin1String("name")))
        document.name = string(QStringLiteral("name"), root.value(QLatin1String("name")));
    if (root.contains(QLatin1String("fps"))) {
        document.fps = number(QStringLiteral("fps"), root.value(QLatin1String("fps")));
        if (!(document.fps > 0))
            fail(QStringLiteral("fps"), QStringLiteral("must be greater than 0"));
    }
    if (root.contains(QLatin1String("frames"))) {
        const JsonValue &frames
            = array(QStringLiteral("frames"), root.value(QLatin1String("frames")));
        if (frames.size() != 2)
            fail(QStringLiteral("frames"), QStringLiteral("expected [first, last]"));
        document.firstFrame = number(QStringLiteral("frames[0]"), frames[0]);
        document.lastFrame = number(QStringLiteral("frames[1]"), frames[1]);
        if (document.lastFrame < document.firstFrame)
            fail(QStringLiteral("frames"), QStringLiteral("the last frame comes before the first"));
    }
    if (root.contains(QLatin1String("skin"))) {
        const JsonValue &skin = object(QStringLiteral("skin"), root.value(QLatin1String("skin")));
        for (const JsonValue::Member m : skin.members()) {
            if (m.name == "preserve_volume") {
                if (!m.value.isBool())
                    wrongType(QStringLiteral("skin.preserve_volume"), m.value, "true or false");
                document.preserveVolume = m.value.toBool();
            } else {
                document.skinUnknownMembers.insert(m.key(), m.value.toQJsonValue());
            }
        }
    }
    std::vector<Ball> balls;
    if (root.contains(QLatin1String("balls"))) {
        const JsonValue &array
            = nereid::array(QStringLiteral("balls"), root.value(QLatin1String("balls")));
        balls.reserve(array.size());
        for (qsizetype i = 0; i < array.size(); ++i)
            balls.push_back(readBall(element(QStringLiteral("balls"), i), array[i]));
    }
    checkReferences(balls);
    document.graph = BallGraph(std::move(balls));

    static const std::unordered_set<std::string_view> known{
        "format", "version", "name", "fps", "frames", "balls", "skin"};
    for (const JsonValue::Member m : root.members()) {
        if (!known.count(m.name))
            document.unknownMembers.insert(m.key(), m.value.toQJsonValue());
    }
    return document;
}

} // namespace

LoadResult parseDocument(const QByteArray &json)
{
    LoadResult result;
    try {
        result.document = readDocument(json);
    } catch (const InvalidDocument &invalid) {
        result.error = invalid.message;
    }
    return result;
}

LoadResult loadDocument(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        LoadResult result;
        result.error = QStringLiteral("cannot open %1: %2").arg(path, file.errorString());
        return result;
    }
    return parseDocument(file.readAll());
}

} // namespace nereid
