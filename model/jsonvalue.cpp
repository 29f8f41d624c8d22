#include "model/jsonvalue.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cstring>

namespace nereid {

const JsonValue *JsonValue::find(QLatin1String name) const
{
    // Last match wins, as when a parser overwrites repeated names.
    for (auto it = m_members.rbegin(); it != m_members.rend(); ++it) {
        if (it->name.size() == static_cast<std::size_t>(name.size())
            && std::memcmp(it->name.data(), name.data(), it->name.size()) == 0)
            return &it->value;
    }
    return nullptr;
}

const JsonValue &JsonValue::value(QLatin1String name) const
{
    static const JsonValue null;
    const JsonValue *found = find(name);
    return found ? *found : null;
}

QJsonValue JsonValue::toQJsonValue() const
{
    switch (m_type) {
    case Type::Null:
        return QJsonValue(QJsonValue::Null);
    case Type::Bool:
        return m_bool;
    case Type::Number:
        return m_number;
    case Type::String:
        return m_string;
    case Type::Array: {
        QJsonArray array;
        for (const JsonValue &item : m_items)
            array.append(item.toQJsonValue());
        return array;
    }
    case Type::Object: {
        QJsonObject object;
        for (const Member &member : m_members)
            object.insert(member.key(), member.value.toQJsonValue());
        return object;
    }
    }
    return {};
}

JsonValue JsonValue::boolean(bool value)
{
    JsonValue result(Type::Bool);
    result.m_bool = value;
    return result;
}

JsonValue JsonValue::number(double value)
{
    JsonValue result(Type::Number);
    result.m_number = value;
    return result;
}

JsonValue JsonValue::string(QString value)
{
    JsonValue result(Type::String);
    result.m_string = std::move(value);
    return result;
}

} // namespace nereid
