#include "model/jsonvalue.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cstring>

namespace nereid {

QString JsonValue::toString() const
{
    const std::string_view bytes = utf8();
    return isString() ? QString::fromUtf8(bytes.data(), qsizetype(bytes.size())) : QString();
}

std::string_view JsonValue::utf8() const
{
    if (!isString())
        return {};
    const JsonTree::Node &node = m_tree->nodes[m_index];
    return std::string_view(m_tree->strings).substr(node.first, node.count);
}

JsonValue JsonValue::value(QLatin1String name) const
{
    if (!isObject())
        return {};
    const JsonTree::Node &node = m_tree->nodes[m_index];
    for (std::uint32_t i = node.count; i-- > 0;) {
        const std::uint32_t child = m_tree->children[node.first + i];
        const JsonTree::Node &member = m_tree->nodes[child];
        if (member.nameLength == static_cast<std::uint32_t>(name.size())
            && std::memcmp(m_tree->names.data() + member.nameOffset, name.data(), member.nameLength)
                   == 0)
            return JsonValue(m_tree, child);
    }
    return {};
}

JsonValue::Members JsonValue::members() const
{
    return Members(isObject() ? *this : JsonValue());
}

QJsonValue JsonValue::toQJsonValue() const
{
    switch (type()) {
    case Type::Null:
        return QJsonValue(QJsonValue::Null);
    case Type::Bool:
        return toBool();
    case Type::Number:
        return toDouble();
    case Type::String:
        return toString();
    case Type::Array: {
        QJsonArray array;
        for (qsizetype i = 0; i < size(); ++i)
            array.append((*this)[i].toQJsonValue());
        return array;
    }
    case Type::Object: {
        QJsonObject object;
        for (const Member &member : members())
            object.insert(member.key(), member.value.toQJsonValue());
        return object;
    }
    }
    return {};
}

} // namespace nereid
