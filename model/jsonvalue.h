#pragma once

#include <QJsonValue>
#include <QLatin1String>
#include <QString>

#include <string>
#include <vector>

namespace nereid {

/// A parsed JSON value, built for reading documents fast: arrays and objects are plain vectors,
/// member names plain UTF-8. The reader's accessors mirror QJsonValue's names; toQJsonValue()
/// converts the rare unknown members the document keeps.
class JsonValue
{
public:
    enum class Type { Null, Bool, Number, String, Array, Object };
    struct Member;

    JsonValue() = default;
    explicit JsonValue(Type type)
        : m_type(type)
    {}

    Type type() const { return m_type; }
    bool isNull() const { return m_type == Type::Null; }
    bool isBool() const { return m_type == Type::Bool; }
    bool isDouble() const { return m_type == Type::Number; }
    bool isString() const { return m_type == Type::String; }
    bool isArray() const { return m_type == Type::Array; }
    bool isObject() const { return m_type == Type::Object; }

    bool toBool() const { return m_bool; }
    double toDouble() const { return m_number; }
    const QString &toString() const { return m_string; }

    /// Array elements.
    qsizetype size() const { return static_cast<qsizetype>(m_items.size()); }
    bool isEmpty() const { return m_items.empty(); }
    const JsonValue &operator[](qsizetype index) const { return m_items[index]; }

    /// Object members, in file order (a repeated name: the last one counts).
    const std::vector<Member> &members() const { return m_members; }
    bool contains(QLatin1String name) const { return find(name) != nullptr; }
    /// The member's value, or a null value when there is none.
    const JsonValue &value(QLatin1String name) const;
    const JsonValue *find(QLatin1String name) const;

    QJsonValue toQJsonValue() const;

    // Building (the parser).
    static JsonValue boolean(bool value);
    static JsonValue number(double value);
    static JsonValue string(QString value);
    std::vector<JsonValue> &items() { return m_items; }
    std::vector<Member> &mutableMembers() { return m_members; }

private:
    Type m_type = Type::Null;
    bool m_bool = false;
    double m_number = 0;
    QString m_string;
    std::vector<JsonValue> m_items;
    std::vector<Member> m_members;
};

struct JsonValue::Member
{
    std::string name; ///< UTF-8
    JsonValue value;
    QString key() const { return QString::fromStdString(name); }
};

} // namespace nereid
