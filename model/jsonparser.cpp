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

    std::optional<JsonValue> document(QString *error)
    {
        skipSpace();
        JsonValue value = parseValue(0);
        if (m_error.isEmpty()) {
            skipSpace();
            if (m_p != m_end)
                fail("unexpected text after the document");
        }
        if (!m_error.isEmpty()) {
            *error = m_error;
            return std::nullopt;
        }
        return value;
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

    JsonValue parseValue(int depth)
    {
        if (m_p >= m_end) {
            fail("the text ends where a value should be");
            return {};
        }
        switch (*m_p) {
        case '{':
            return parseObject(depth + 1);
        case '[':
            return parseArray(depth + 1);
        case '"': {
            QString text;
            if (parseString(&text))
                return JsonValue::string(std::move(text));
            return {};
        }
        case 't':
            if (consume("true"))
                return JsonValue::boolean(true);
            break;
        case 'f':
            if (consume("false"))
                return JsonValue::boolean(false);
            break;
        case 'n':
            if (consume("null"))
                return JsonValue();
            break;
        default:
            if (*m_p == '-' || (*m_p >= '0' && *m_p <= '9'))
                return parseNumber();
            break;
        }
        fail("unexpected character");
        return {};
    }

    JsonValue parseNumber()
    {
        // Check the JSON grammar, then let from_chars convert exactly.
        const char *start = m_p;
        const char *p = m_p;
        if (p < m_end && *p == '-')
            ++p;
        if (p < m_end && *p == '0') {
            ++p;
        } else if (p < m_end && *p >= '1' && *p <= '9') {
            while (p < m_end && *p >= '0' && *p <= '9')
                ++p;
        } else {
            fail("malformed number");
            return {};
        }
        if (p < m_end && *p == '.') {
            ++p;
            if (p >= m_end || *p < '0' || *p > '9') {
                m_p = p;
                fail("malformed number");
                return {};
            }
            while (p < m_end && *p >= '0' && *p <= '9')
                ++p;
        }
        if (p < m_end && (*p == 'e' || *p == 'E')) {
            ++p;
            if (p < m_end && (*p == '+' || *p == '-'))
                ++p;
            if (p >= m_end || *p < '0' || *p > '9') {
                m_p = p;
                fail("malformed number");
                return {};
            }
            while (p < m_end && *p >= '0' && *p <= '9')
                ++p;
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
            return {};
        }
        m_p = p;
        return JsonValue::number(value);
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

    bool parseString(QString *out)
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
            *out = QString::fromUtf8(start, m_p - start);
            ++m_p;
            return true;
        }
        QByteArray utf8(start, m_p - start);
        QString result;
        while (m_p < m_end && *m_p != '"') {
            const char c = *m_p;
            if (static_cast<unsigned char>(c) < 0x20) {
                fail("control character in a string");
                return false;
            }
            if (c != '\\') {
                utf8.append(c);
                ++m_p;
                continue;
            }
            ++m_p;
            if (m_p >= m_end)
                break;
            const char escape = *m_p++;
            switch (escape) {
            case '"':
                utf8.append('"');
                break;
            case '\\':
                utf8.append('\\');
                break;
            case '/':
                utf8.append('/');
                break;
            case 'b':
                utf8.append('\b');
                break;
            case 'f':
                utf8.append('\f');
                break;
            case 'n':
                utf8.append('\n');
                break;
            case 'r':
                utf8.append('\r');
                break;
            case 't':
                utf8.append('\t');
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
                utf8.append(QString::fromUcs4(&character, 1).toUtf8());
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
        *out = QString::fromUtf8(utf8);
        return true;
    }

    bool parseName(std::string *out)
    {
        const char *start = m_p + 1;
        const char *p = start;
        while (p < m_end && *p != '"' && *p != '\\' && static_cast<unsigned char>(*p) >= 0x20)
            ++p;
        if (p < m_end && *p == '"') {
            out->assign(start, p);
            m_p = p + 1;
            return true;
        }
        QString name;
        if (!parseString(&name))
            return false;
        *out = name.toStdString();
        return true;
    }

    JsonValue parseArray(int depth)
    {
        if (depth > kMaxDepth) {
            fail("nested too deeply");
            return {};
        }
        ++m_p;
        JsonValue array(JsonValue::Type::Array);
        skipSpace();
        if (m_p < m_end && *m_p == ']') {
            ++m_p;
            return array;
        }
        while (m_error.isEmpty()) {
            skipSpace();
            array.items().push_back(parseValue(depth));
            skipSpace();
            if (m_p < m_end && *m_p == ',') {
                ++m_p;
                continue;
            }
            if (m_p < m_end && *m_p == ']') {
                ++m_p;
                return array;
            }
            fail("expected ',' or ']'");
        }
        return {};
    }

    JsonValue parseObject(int depth)
    {
        if (depth > kMaxDepth) {
            fail("nested too deeply");
            return {};
        }
        ++m_p;
        JsonValue object(JsonValue::Type::Object);
        skipSpace();
        if (m_p < m_end && *m_p == '}') {
            ++m_p;
            return object;
        }
        while (m_error.isEmpty()) {
            skipSpace();
            if (m_p >= m_end || *m_p != '"') {
                fail("expected a member name in quotes");
                break;
            }
            std::string key;
            if (!parseName(&key))
                break;
            skipSpace();
            if (m_p >= m_end || *m_p != ':') {
                fail("expected ':'");
                break;
            }
            ++m_p;
            skipSpace();
            object.mutableMembers().push_back({std::move(key), parseValue(depth)});
            skipSpace();
            if (m_p < m_end && *m_p == ',') {
                ++m_p;
                continue;
            }
            if (m_p < m_end && *m_p == '}') {
                ++m_p;
                return object;
            }
            fail("expected ',' or '}'");
        }
        return {};
    }

    const char *m_begin;
    const char *m_p;
    const char *m_end;
    QString m_error;
};

} // namespace

std::optional<JsonValue> parseJson(const QByteArray &text, QString *error)
{
    return Parser(text).document(error);
}

} // namespace nereid
