// Writing `.nereid` documents: a fixed layout so that save → load → save is byte-stable.
#include "model/documentio.h"

#include "model/jsonnumber.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <cstdio>

namespace nereid {

namespace {

class Writer
{
public:
    QByteArray &out() { return m_out; }

    void raw(const char *text) { m_out.append(text); }
    void number(double value) { appendJsonNumber(m_out, value); }
    void string(const QString &text)
    {
        const QByteArray utf8 = text.toUtf8();
        m_out.append('"');
        for (char c : utf8) {
            switch (c) {
            case '"':
                m_out.append("\\\"");
                break;
            case '\\':
                m_out.append("\\\\");
                break;
            case '\n':
                m_out.append("\\n");
                break;
            case '\t':
                m_out.append("\\t");
                break;
            case '\r':
                m_out.append("\\r");
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char escape[8];
                    std::snprintf(escape, sizeof escape, "\\u%04x", c);
                    m_out.append(escape);
                } else {
                    m_out.append(c);
                }
            }
        }
        m_out.append('"');
    }
    void key(const char *name)
    {
        m_out.append('"');
        m_out.append(name);
        m_out.append("\": ");
    }
    /// Any JSON value, compact (for kept unknown members).
    void json(const QJsonValue &value)
    {
        QByteArray text = QJsonDocument(QJsonArray{value}).toJson(QJsonDocument::Compact);
        m_out.append(text.mid(1, text.size() - 2));
    }
    void unknownMembers(const QJsonObject &members, const char *separator)
    {
        for (auto it = members.begin(); it != members.end(); ++it) {
            m_out.append(separator);
            string(it.key());
            m_out.append(": ");
            json(it.value());
        }
    }

private:
    QByteArray m_out;
};

template<typename WriteValue>
void keys(Writer &w, std::size_t count, Extrapolation extrapolation, const WriteValue &writeKeyBody)
{
    w.raw("{\"keys\": [");
    for (std::size_t i = 0; i < count; ++i) {
        if (i)
            w.raw(", ");
        writeKeyBody(i);
    }
    w.raw("], \"extrapolation\": \"");
    w.raw(extrapolationName(extrapolation));
    w.raw("\"}");
}

void handle(Writer &w, const Eigen::Vector2d &offset)
{
    w.raw("[");
    w.number(offset.x());
    w.raw(", ");
    w.number(offset.y());
    w.raw("]");
}

void channel(Writer &w, const Channel &c)
{
    if (!c.isAnimated()) {
        w.number(c.staticValue());
        return;
    }
    keys(w, c.keys().size(), c.extrapolation(), [&](std::size_t i) {
        const Key &k = c.keys()[i];
        w.raw("{\"frame\": ");
        w.number(k.frame);
        w.raw(", \"value\": ");
        w.number(k.value);
        w.raw(", \"interp\": \"");
        w.raw(interpolationName(k.interp));
        w.raw("\", \"handles\": \"");
        w.raw(handleTypeName(k.handles));
        w.raw("\"");
        if (k.handles == HandleType::Free || k.handles == HandleType::Aligned) {
            w.raw(", \"left\": ");
            handle(w, k.left);
            w.raw(", \"right\": ");
            handle(w, k.right);
        }
        w.raw("}");
    });
}

void quaternion(Writer &w, const Eigen::Quaterniond &q)
{
    w.raw("[");
    w.number(q.w());
    w.raw(", ");
    w.number(q.x());
    w.raw(", ");
    w.number(q.y());
    w.raw(", ");
    w.number(q.z());
    w.raw("]");
}

void rotation(Writer &w, const QuatChannel &c)
{
    if (!c.isAnimated()) {
        quaternion(w, c.staticValue());
        return;
    }
    keys(w, c.keys().size(), c.extrapolation(), [&](std::size_t i) {
        const QuatChannel::Key &k = c.keys()[i];
        w.raw("{\"frame\": ");
        w.number(k.frame);
        w.raw(", \"value\": ");
        quaternion(w, k.value);
        w.raw(", \"interp\": \"");
        w.raw(interpolationName(k.interp));
        w.raw("\"}");
    });
}

void ball(Writer &w, const Ball &b)
{
    w.raw("{");
    w.key("id");
    w.number(b.id);
    if (!b.name.isEmpty()) {
        w.raw(", ");
        w.key("name");
        w.string(b.name);
    }
    if (!b.parents.empty()) {
        w.raw(", ");
        w.key("parents");
        w.raw("[");
        for (std::size_t i = 0; i < b.parents.size(); ++i) {
            if (i)
                w.raw(", ");
            w.number(b.parents[i]);
        }
        w.raw("]");
    }
    w.raw(", ");
    w.key("radius");
    channel(w, b.radius);
    switch (b.kind()) {
    case BallKind::Ball0:
        w.raw(", ");
        w.key("translation");
        w.raw("[");
        for (int axis = 0; axis < 3; ++axis) {
            if (axis)
                w.raw(", ");
            channel(w, b.translation[axis]);
        }
        w.raw("], ");
        w.key("rotation");
        rotation(w, b.rotation);
        break;
    case BallKind::Ball1:
        w.raw(", ");
        w.key("theta1");
        channel(w, b.theta1);
        w.raw(", ");
        w.key("theta2");
        channel(w, b.theta2);
        break;
    case BallKind::Ball2:
        w.raw(", ");
        w.key("phi");
        channel(w, b.phi);
        break;
    case BallKind::Ball3:
        w.raw(", ");
        w.key("side");
        w.number(b.side);
        break;
    }
    w.unknownMembers(b.unknownMembers, ", ");
    w.raw("}");
}

} // namespace

QByteArray serializeDocument(const DocumentData &document)
{
    Writer w;
    w.out().reserve(document.graph.size() * 120 + 256);
    w.raw("{\n  ");
    w.key("format");
    w.raw("\"nereid\",\n  ");
    w.key("version");
    w.number(kFormatVersion);
    w.raw(",\n  ");
    w.key("name");
    w.string(document.name);
    w.raw(",\n  ");
    w.key("fps");
    w.number(document.fps);
    w.raw(",\n  ");
    w.key("frames");
    w.raw("[");
    w.number(document.firstFrame);
    w.raw(", ");
    w.number(document.lastFrame);
    w.raw("],\n  ");
    w.key("balls");
    w.raw("[");
    const std::vector<int> &order = document.graph.order();
    for (std::size_t i = 0; i < order.size(); ++i) {
        w.raw(i ? ",\n    " : "\n    ");
        ball(w, document.graph.atSlot(order[i]));
    }
    w.raw(order.empty() ? "],\n  " : "\n  ],\n  ");
    w.key("skin");
    w.raw("{");
    w.key("preserve_volume");
    w.raw(document.preserveVolume ? "true" : "false");
    w.unknownMembers(document.skinUnknownMembers, ", ");
    w.raw("}");
    w.unknownMembers(document.unknownMembers, ",\n  ");
    w.raw("\n}\n");
    return std::move(w.out());
}

bool saveDocument(const DocumentData &document, const QString &path, QString *error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    const QByteArray bytes = serializeDocument(document);
    if (file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = QStringLiteral("saving %1 failed (%2); the old file is unchanged")
                         .arg(path, file.errorString());
        file.cancelWriting();
        return false;
    }
    return true;
}

} // namespace nereid
