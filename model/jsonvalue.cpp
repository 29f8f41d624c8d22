#include "model/jsonvalue.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cstring>

namespace nereid {

JsonValue::Type JsonValue::type() const
{
    return m_tree ? m_tree->nodes[m_index].type : Type::Null;
}

bool JsonValue::toBool() const
{
    return m_tree && m_tree->nodes[m_index].boolean;
}

double JsonValue::toDouble() const
{
    return m_tree ? m_tree->nodes[m_index].number : 0.0;
}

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

qsizetype JsonValue::size() const
{
    if (!isArray() && !isObject())
        return 0;
    return m_tree->nodes[m_index].count;
}

JsonValue JsonValue::operator[](qsizetype index) const
{
    const JsonTree::Node &node = m_tree->nodes[m_index];
    return JsonValue(m_tree, m_tree->children[node.first + static_cast<std::uint32_t>(index)]);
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

JsonValue::Member JsonValue::Members::iterator::operator*() const
{
    const JsonValue value = (*m_object)[m_position];
    const JsonTree::Node &node = value.m_tree->nodes[value.m_index];
    return {std::string_view(value.m_tree->names.data() + node.nameOffset, node.nameLength), value};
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
