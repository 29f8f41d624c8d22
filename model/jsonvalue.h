#pragma once

#include <QJsonValue>
#include <QLatin1String>
#include <QString>

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace nereid {

class JsonTree;

/// A handle on one value of a parsed JsonTree (valid while the tree lives). Accessors mirror
/// QJsonValue's names; a missing member reads as null. Built for loading big documents fast:
/// the tree is a few flat arrays, not one allocation per value.
class JsonValue
{
public:
    enum class Type : std::uint8_t { Null, Bool, Number, String, Array, Object };
    struct Member;
    class Members;

    JsonValue() = default;

    Type type() const;
    bool isNull() const { return type() == Type::Null; }
    bool isBool() const { return type() == Type::Bool; }
    bool isDouble() const { return type() == Type::Number; }
    bool isString() const { return type() == Type::String; }
    bool isArray() const { return type() == Type::Array; }
    bool isObject() const { return type() == Type::Object; }

    /// False for the null value a missing member reads as; true for every value in the tree.
    bool exists() const { return m_tree != nullptr; }

    bool toBool() const;
    double toDouble() const;
    QString toString() const;
    /// A string's bytes, UTF-8 as decoded from the file (empty for a non-string).
    std::string_view utf8() const;

    /// Number of elements (array) or members (object).
    qsizetype size() const;
    bool isEmpty() const { return size() == 0; }
    /// Array element \a index (precondition: 0 ≤ index < size()).
    JsonValue operator[](qsizetype index) const;

    bool contains(QLatin1String name) const { return value(name).exists(); }
    /// The member \a name (the last one when repeated), or a null value.
    JsonValue value(QLatin1String name) const;
    Members members() const;

    QJsonValue toQJsonValue() const;

private:
    friend class JsonTree;
    JsonValue(const JsonTree *tree, std::uint32_t index)
        : m_tree(tree)
        , m_index(index)
    {}
    const JsonTree *m_tree = nullptr;
    std::uint32_t m_index = 0;
};

/// One member of an object.
struct JsonValue::Member
{
    std::string_view name; ///< UTF-8
    JsonValue value;
    QString key() const { return QString::fromUtf8(name.data(), qsizetype(name.size())); }
};

/// The members of an object, in file order.
class JsonValue::Members
{
public:
    class iterator
    {
    public:
        Member operator*() const;
        iterator &operator++()
        {
            ++m_position;
            return *this;
        }
        bool operator!=(const iterator &other) const { return m_position != other.m_position; }

    private:
        friend class Members;
        iterator(const JsonValue *object, qsizetype position)
            : m_object(object)
            , m_position(position)
        {}
        const JsonValue *m_object;
        qsizetype m_position;
    };
    iterator begin() const { return iterator(&m_object, 0); }
    iterator end() const { return iterator(&m_object, m_object.size()); }

private:
    friend class JsonValue;
    explicit Members(JsonValue object)
        : m_object(object)
    {}
    JsonValue m_object;
};

/// A parsed JSON text: nodes in flat arrays. Made by parseJson().
class JsonTree
{
public:
    JsonValue root() const { return JsonValue(this, 0); }

    /// 20 bytes: a big document has millions, so a number shares the space of first/count.
    struct Node
    {
        JsonValue::Type type = JsonValue::Type::Null;
        bool boolean = false;
        std::uint32_t first = 0; ///< children index (array, object) or offset in strings (string)
        std::uint32_t count = 0; ///< children, or the string's length in bytes
        std::uint32_t nameOffset = 0; ///< this node's member name in m_names, if in an object
        std::uint32_t nameLength = 0;

        double number() const
        {
            return std::bit_cast<double>(std::uint64_t(first) | std::uint64_t(count) << 32);
        }
        void setNumber(double value)
        {
            const auto bits = std::bit_cast<std::uint64_t>(value);
            first = static_cast<std::uint32_t>(bits);
            count = static_cast<std::uint32_t>(bits >> 32);
        }
    };
    std::vector<Node> nodes;
    std::vector<std::uint32_t> children;
    std::string strings; ///< every string value's UTF-8, one after another
    std::string names;
};

// The accessors the loader calls for every value, inline.

inline JsonValue::Type JsonValue::type() const
{
    return m_tree ? m_tree->nodes[m_index].type : Type::Null;
}

inline bool JsonValue::toBool() const
{
    return m_tree && m_tree->nodes[m_index].boolean;
}

inline double JsonValue::toDouble() const
{
    return m_tree && type() == Type::Number ? m_tree->nodes[m_index].number() : 0.0;
}

inline qsizetype JsonValue::size() const
{
    const Type t = type();
    return t == Type::Array || t == Type::Object ? m_tree->nodes[m_index].count : 0;
}

inline JsonValue JsonValue::operator[](qsizetype index) const
{
    const JsonTree::Node &node = m_tree->nodes[m_index];
    return JsonValue(m_tree, m_tree->children[node.first + static_cast<std::uint32_t>(index)]);
}

inline JsonValue::Member JsonValue::Members::iterator::operator*() const
{
    const JsonValue value = (*m_object)[m_position];
    const JsonTree::Node &node = value.m_tree->nodes[value.m_index];
    return {std::string_view(value.m_tree->names.data() + node.nameOffset, node.nameLength), value};
}

} // namespace nereid
