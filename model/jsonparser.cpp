#include "model/jsonparser.h"

#include <charconv>
#include <cmath>

namespace nereid {

namespace {

constexpr int kMaxDepth = 256;

class Parser
{
public:
    explicit Parser(const QByteArray &text)
        : m_begin(text.constData())
        , m_p(text.constData())
        , m_end(text.constData() + text.size())
    {}

    std::optional<JsonTree> document(QString *error)
    {
        m_tree.nodes.reserve(static_cast<std::size_t>(m_end - m_begin) / 16 + 16);
        m_tree.children.reserve(static_cast<std::size_t>(m_end - m_begin) / 16 + 16);
        skipSpace();
        parseValue(0);
        if (m_error.isEmpty()) {
            skipSpace();
            if (m_p != m_end)
                fail("unexpected text after the document");
        }
        if (!m_error.isEmpty()) {
            *error = m_error;
            return std::nullopt;
        }
        return std::move(m_tree);
    }

private:
    void fail(const char *what)
    {
        if (!m_error.isEmpty())
            return;
        int line = 1, column = 1;
        for (const char *c = m_begin; c < m_p && c < m_end; ++c) {
            if (*c == '\n') {
                ++line;
                column = 1;
            } else if ((static_cast<unsigned char>(*c) & 0xC0) != 0x80) {
                ++column;
            }
        }
        m_error = QStringLiteral("line %1, column %2: not valid JSON (%3)")
                      .arg(line)
                      .arg(column)
                      .arg(QString::fromLatin1(what));
        m_p = m_end;
    }

    void skipSpace()
    {
        while (m_p < m_end && (*m_p == ' ' || *m_p == '\n' || *m_p == '\t' || *m_p == '\r'))
            ++m_p;
    }

    bool consume(const char *word)
    {
        const char *p = m_p;
        for (; *word; ++word, ++p) {
            if (p >= m_end || *p != *word)
                return false;
        }
        m_p = p;
        return true;
    }

    /// Appends a node and returns its index.
    std::uint32_t addNode(JsonValue::Type type)
    {
        m_tree.nodes.emplace_back();
        m_tree.nodes.back().type = type;
        return static_cast<std::uint32_t>(m_tree.nodes.size() - 1);
    }

    std::uint32_t parseValue(int depth)
    {
        if (m_p >= m_end) {
            fail("the text ends where a value should be");
            return addNode(JsonValue::Type::Null);
        }
        switch (*m_p) {
        case '{':
            return parseObject(depth + 1);
        case '[':
            return parseArray(depth + 1);
        case '"': {
            const std::uint32_t node = addNode(JsonValue::Type::String);
            const std::size_t offset = m_tree.strings.size();
            if (parseString(&m_tree.strings)) {
                m_tree.nodes[node].first = static_cast<std::uint32_t>(offset);
                m_tree.nodes[node].count
                    = static_cast<std::uint32_t>(m_tree.strings.size() - offset);
            } else {
                m_tree.nodes[node].type = JsonValue::Type::Null;
            }
            return node;
        }
        case 't':
            if (consume("true")) {
                const std::uint32_t node = addNode(JsonValue::Type::Bool);
                m_tree.nodes[node].boolean = true;
                return node;
            }
            break;
        case 'f':
            if (consume("false"))
                return addNode(JsonValue::Type::Bool);
            break;
        case 'n':
            if (consume("null"))
                return addNode(JsonValue::Type::Null);
            break;
        default:
            if (*m_p == '-' || (*m_p >= '0' && *m_p <= '9'))
                return parseNumber();
            break;
        }
        fail("unexpected character");
        return addNode(JsonValue::Type::Null);
    }

    std::uint32_t parseNumber()
    {
        // Check the JSON grammar, gathering the digits on the way; from_chars converts exactly
        // whatever the fast path below cannot.
        const char *start = m_p;
        const char *p = m_p;
        std::uint64_t mantissa = 0;
        int digits = 0;
        int fractionDigits = 0;
        bool hasExponent = false;
        const auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
        const auto takeDigits = [&] {
            // Past 19 digits the mantissa wraps, harmlessly: the fast path is not taken then.
            for (; p < m_end && isDigit(*p); ++p, ++digits)
                mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
        };
        const bool negative = p < m_end && *p == '-';
        if (negative)
            ++p;
        if (p < m_end && *p == '0') {
            ++p;
            ++digits;
        } else if (p < m_end && *p >= '1' && *p <= '9') {
            takeDigits();
        } else {
            fail("malformed number");
            return addNode(JsonValue::Type::Null);
        }
        if (p < m_end && *p == '.') {
            ++p;
            if (p >= m_end || !isDigit(*p)) {
                m_p = p;
                fail("malformed number");
                return addNode(JsonValue::Type::Null);
            }
            const int before = digits;
            takeDigits();
            fractionDigits = digits - before;
        }
        if (p < m_end && (*p == 'e' || *p == 'E')) {
            hasExponent = true;
            ++p;
            if (p < m_end && (*p == '+' || *p == '-'))
                ++p;
            if (p >= m_end || !isDigit(*p)) {
                m_p = p;
                fail("malformed number");
                return addNode(JsonValue::Type::Null);
            }
            while (p < m_end && isDigit(*p))
                ++p;
        }
        // Clinger's fast path: an integer below 2^53 divided by an exact power of ten is one
        // correctly rounded operation, so it gives the same double as from_chars.
        static constexpr double kPowersOfTen[]
            = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
               1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
        if (!hasExponent && digits <= 19 && mantissa <= (std::uint64_t(1) << 53)
            && fractionDigits <= 22) {
            double value = static_cast<double>(mantissa);
            if (fractionDigits > 0)
                value /= kPowersOfTen[fractionDigits];
            m_p = p;
            const std::uint32_t node = addNode(JsonValue::Type::Number);
            m_tree.nodes[node].setNumber(negative ? -value : value);
            return node;
        }
        double value = 0;
        const auto result = std::from_chars(start, p, value);
        if (result.ec == std::errc::result_out_of_range) {
            // Too large: report as a non-finite number for the document checks to name.
            value = (*start == '-') ? -HUGE_VAL : HUGE_VAL;
            bool tiny = false;
            for (const char *c = start; c < p; ++c) {
                if (*c == 'e' || *c == 'E') {
                    tiny = c + 1 < p && c[1] == '-';
                    break;
                }
            }
            if (tiny)
                value = 0;
        } else if (result.ec != std::errc()) {
            fail("malformed number");
            return addNode(JsonValue::Type::Null);
        }
        m_p = p;
        const std::uint32_t node = addNode(JsonValue::Type::Number);
        m_tree.nodes[node].setNumber(value);
        return node;
    }

    static int hexDigit(char c)
    {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        return -1;
    }

    bool parseHex4(unsigned *out)
    {
        if (m_end - m_p < 4) {
            fail("short \\u escape");
            return false;
        }
        unsigned value = 0;
        for (int i = 0; i < 4; ++i) {
            const int digit = hexDigit(m_p[i]);
            if (digit < 0) {
                fail("bad \\u escape");
                return false;
            }
            value = value * 16 + static_cast<unsigned>(digit);
        }
        m_p += 4;
        *out = value;
        return true;
    }

    /// Reads a string, appending its decoded UTF-8 to \a out.
    bool parseString(std::string *out)
    {
        ++m_p; // opening quote
        const char *start = m_p;
        // Fast path: no escapes.
        while (m_p < m_end && *m_p != '"' && *m_p != '\\') {
            if (static_cast<unsigned char>(*m_p) < 0x20) {
                fail("control character in a string");
                return false;
            }
            ++m_p;
        }
        if (m_p >= m_end) {
            fail("unterminated string");
            return false;
        }
        if (*m_p == '"') {
            out->append(start, m_p);
            ++m_p;
            return true;
        }
        std::string &utf8 = *out;
        utf8.append(start, m_p);
        while (m_p < m_end && *m_p != '"') {
            const char c = *m_p;
            if (static_cast<unsigned char>(c) < 0x20) {
                fail("control character in a string");
                return false;
            }
            if (c != '\\') {
                utf8.push_back(c);
                ++m_p;
                continue;
            }
            ++m_p;
            if (m_p >= m_end)
                break;
            const char escape = *m_p++;
            switch (escape) {
            case '"':
                utf8.push_back('"');
                break;
            case '\\':
                utf8.push_back('\\');
                break;
            case '/':
                utf8.push_back('/');
                break;
            case 'b':
                utf8.push_back('\b');
                break;
            case 'f':
                utf8.push_back('\f');
                break;
            case 'n':
                utf8.push_back('\n');
                break;
            case 'r':
                utf8.push_back('\r');
                break;
            case 't':
                utf8.push_back('\t');
                break;
            case 'u': {
                unsigned code = 0;
                if (!parseHex4(&code))
                    return false;
                if (code >= 0xD800 && code <= 0xDBFF && m_end - m_p >= 6 && m_p[0] == '\\'
                    && m_p[1] == 'u') {
                    m_p += 2;
                    unsigned low = 0;
                    if (!parseHex4(&low))
                        return false;
                    if (low >= 0xDC00 && low <= 0xDFFF)
                        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
                    else
                        code = 0xFFFD;
                } else if (code >= 0xD800 && code <= 0xDFFF) {
                    code = 0xFFFD;
                }
                const char32_t character = code;
                utf8.append(QString::fromUcs4(&character, 1).toStdString());
                break;
            }
            default:
                fail("unknown escape in a string");
                return false;
            }
        }
        if (m_p >= m_end) {
            fail("unterminated string");
            return false;
        }
        ++m_p;
        return true;
    }

    /// Reads a member name, appending its UTF-8 to \a out.
    bool parseName(std::string *out)
    {
        const char *start = m_p + 1;
        const char *p = start;
        while (p < m_end && *p != '"' && *p != '\\' && static_cast<unsigned char>(*p) >= 0x20)
            ++p;
        if (p < m_end && *p == '"') {
            out->append(start, p);
            m_p = p + 1;
            return true;
        }
        // Escapes: decode, then through QString as any name with invalid UTF-8 always went.
        std::string name;
        if (!parseString(&name))
            return false;
        out->append(QString::fromUtf8(name.data(), qsizetype(name.size())).toStdString());
        return true;
    }

    /// Moves the child indices pushed since \a mark into the tree as \a node's children.
    void closeContainer(std::uint32_t node, std::size_t mark)
    {
        JsonTree::Node &container = m_tree.nodes[node];
        container.first = static_cast<std::uint32_t>(m_tree.children.size());
        container.count = static_cast<std::uint32_t>(m_stack.size() - mark);
        m_tree.children.insert(m_tree.children.end(),
                               m_stack.begin() + static_cast<std::ptrdiff_t>(mark),
                               m_stack.end());
        m_stack.resize(mark);
    }

    std::uint32_t parseArray(int depth)
    {
        const std::uint32_t node = addNode(JsonValue::Type::Array);
        if (depth > kMaxDepth) {
            fail("nested too deeply");
            return node;
        }
        ++m_p;
        const std::size_t mark = m_stack.size();
        skipSpace();
        if (m_p < m_end && *m_p == ']') {
            ++m_p;
            closeContainer(node, mark);
            return node;
        }
        while (m_error.isEmpty()) {
            skipSpace();
            const std::uint32_t child = parseValue(depth);
            m_stack.push_back(child);
            skipSpace();
            if (m_p < m_end && *m_p == ',') {
                ++m_p;
                continue;
            }
            if (m_p < m_end && *m_p == ']') {
                ++m_p;
                break;
            }
            fail("expected ',' or ']'");
        }
        closeContainer(node, mark);
        return node;
    }

    std::uint32_t parseObject(int depth)
    {
        const std::uint32_t node = addNode(JsonValue::Type::Object);
        if (depth > kMaxDepth) {
            fail("nested too deeply");
            return node;
        }
        ++m_p;
        const std::size_t mark = m_stack.size();
        skipSpace();
        if (m_p < m_end && *m_p == '}') {
            ++m_p;
            closeContainer(node, mark);
            return node;
        }
        while (m_error.isEmpty()) {
            skipSpace();
            if (m_p >= m_end || *m_p != '"') {
                fail("expected a member name in quotes");
                break;
            }
            const std::uint32_t nameOffset = static_cast<std::uint32_t>(m_tree.names.size());
            if (!parseName(&m_tree.names))
                break;
            const std::uint32_t nameLength
                = static_cast<std::uint32_t>(m_tree.names.size()) - nameOffset;
            skipSpace();
            if (m_p >= m_end || *m_p != ':') {
                fail("expected ':'");
                break;
            }
            ++m_p;
            skipSpace();
            const std::uint32_t child = parseValue(depth);
            m_tree.nodes[child].nameOffset = nameOffset;
            m_tree.nodes[child].nameLength = nameLength;
            m_stack.push_back(child);
            skipSpace();
            if (m_p < m_end && *m_p == ',') {
                ++m_p;
                continue;
            }
            if (m_p < m_end && *m_p == '}') {
                ++m_p;
                break;
            }
            fail("expected ',' or '}'");
        }
        closeContainer(node, mark);
        return node;
    }

    JsonTree m_tree;
    std::vector<std::uint32_t> m_stack;
    const char *m_begin;
    const char *m_p;
    const char *m_end;
    QString m_error;
};

} // namespace

std::optional<JsonTree> parseJson(const QByteArray &text, QString *error)
{
    return Parser(text).document(error);
}

} // namespace nereid
