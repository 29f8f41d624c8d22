// `nereid-cli render FILE [--frame F | --frames A:B] -o OUT [--size WxH] [--skin]`: draws each
// whole frame with the editor viewport's renderer into an offscreen framebuffer and writes it as
// an image (OUT a pattern such as frame_%04d.png for several frames). Needs a display with
// OpenGL 3.3 — main() makes the QGuiApplication when one is there; otherwise this says so.
#include "app/cli/rendercommand.h"
#include "app/cli/clicommands.h"
#include "app/cli/framerange.h"
#include "model/documentio.h"
#include "model/kinematics.h"
#include "views/offscreengl.h"
#include "views/viewcamera.h"
#include "views/viewportrenderer.h"

#ifdef NEREID_HAVE_SKIN
#include "skin/buildskin.h"
#include "skin/poseinput.h"
#include "views/skinsnapshot.h"
#endif

#include <QGuiApplication>
#include <QImage>
#include <QOpenGLFramebufferObject>
#include <QRegularExpression>

#include <cmath>
#include <limits>
#include <optional>

namespace nereid {

namespace {

constexpr int kMinSide = 16;
constexpr int kMaxSide = 8192;

// OUT with its one %d / %0Nd replaced by the frame number (no printf on the user's text).
QString framePath(const QString &pattern, int frame)
{
    static const QRegularExpression conversion(QStringLiteral("%(0?)(\\d*)d"));
    const QRegularExpressionMatch m = conversion.match(pattern);
    if (!m.hasMatch())
        return pattern;
    const int width = m.captured(2).toInt();
    const QString number
        = QStringLiteral("%1").arg(frame, width, 10, QChar(m.captured(1).isEmpty() ? u' ' : u'0'));
    return QString(pattern).replace(m.capturedStart(), m.capturedLength(), number);
}

std::optional<QSize> parseSize(const QString &text)
{
    static const QRegularExpression pattern(QStringLiteral("^(\\d{1,5})x(\\d{1,5})$"));
    const QRegularExpressionMatch m = pattern.match(text);
    if (!m.hasMatch())
        return std::nullopt;
    const QSize size(m.captured(1).toInt(), m.captured(2).toInt());
    if (size.width() < kMinSide || size.height() < kMinSide || size.width() > kMaxSide
        || size.height() > kMaxSide)
        return std::nullopt;
    return size;
}

CliOutput needsDisplay(const QString &why)
{
    return usageError(QStringLiteral("render needs a display with OpenGL 3.3 (%1); run it under "
                                     "xvfb-run -a, for example")
                          .arg(why));
}

// The box around every ball over all the frames, so one camera frames the whole motion.
void growBox(const BallGraph &graph, const Pose &pose, Eigen::Vector3d &low, Eigen::Vector3d &high)
{
    for (int slot : graph.order()) {
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(pose.radii[slot]);
        low = low.cwiseMin(pose.centers[slot] - r);
        high = high.cwiseMax(pose.centers[slot] + r);
    }
}

} // namespace

bool renderDisplayAvailable()
{
    return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY")
           || qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
}

CliOutput renderCommand(const QStringList &words)
{
    QStringList positionals;
    QString output, frameText, rangeText, sizeText = QStringLiteral("960x720");
    bool withSkin = false;
    for (qsizetype i = 0; i < words.size(); ++i) {
        const QString &word = words[i];
        QString *value = word == QLatin1String("-o") || word == QLatin1String("--output") ? &output
                         : word == QLatin1String("--frame")  ? &frameText
                         : word == QLatin1String("--frames") ? &rangeText
                         : word == QLatin1String("--size")   ? &sizeText
                                                             : nullptr;
        if (value) {
            if (i + 1 >= words.size())
                return usageError(QStringLiteral("%1 needs a value").arg(word));
            *value = words[++i];
        } else if (word == QLatin1String("--skin")) {
            withSkin = true;
        } else if (word.startsWith(u'-') && word.size() > 1) {
            return usageError(QStringLiteral("render: unknown option %1").arg(word));
        } else {
            positionals << word;
        }
    }
    if (positionals.size() != 1)
        return usageError(QStringLiteral("render needs exactly one FILE"));
    if (output.isEmpty())
        return usageError(QStringLiteral("render needs -o OUT, e.g. -o frame_%04d.png"));
    QString error;
    const auto parsedFrames = parseFrameOptions(frameText, rangeText, &error);
    if (!parsedFrames)
        return usageError(error);
    const std::vector<double> &frames = *parsedFrames;
    if (frames.size() > 1 && framePath(output, 0) == framePath(output, 1))
        return usageError(QStringLiteral("with --frames, OUT needs a pattern such as "
                                         "frame_%04d.png to make one image per frame"));
    const auto pixels = parseSize(sizeText);
    if (!pixels)
        return usageError(QStringLiteral("--size needs WxH, %1 to %2 pixels each, found \"%3\"")
                              .arg(kMinSide)
                              .arg(kMaxSide)
                              .arg(sizeText));
#ifndef NEREID_HAVE_SKIN
    if (withSkin)
        return usageError(QStringLiteral("--skin: this nereid-cli was built without the skin"));
#endif

    const LoadResult loaded = loadDocument(positionals[0]);
    if (!loaded.document)
        return invalidFile(positionals[0], loaded.error);
    const DocumentData &document = *loaded.document;
    const BallGraph &graph = document.graph;

    if (!qobject_cast<QGuiApplication *>(QCoreApplication::instance()))
        return needsDisplay(QStringLiteral("none was found"));
    OffscreenGL gl;
    if (!gl.create(24))
        return needsDisplay(QStringLiteral("no OpenGL 3.3 context could be made"));

    CliOutput result;
    {
        ViewportRenderer renderer;
        QString glError;
        if (!renderer.initialize(&glError))
            return needsDisplay(QStringLiteral("OpenGL: %1").arg(glError.trimmed()));

        // Posed twice (here for the box, below to draw) rather than kept: a long range of a
        // large creature would not fit in memory.
        const double inf = std::numeric_limits<double>::infinity();
        Eigen::Vector3d low = Eigen::Vector3d::Constant(inf), high = -low;
        Pose pose;
        for (double frame : frames) {
            evaluatePoseInto(pose, graph, frame);
            growBox(graph, pose, low, high);
        }
        ViewCamera camera;
        camera.size = *pixels;
        camera.frameBox(low, high);
        renderer.setGroundZ(std::isfinite(low.z()) ? low.z() : 0);
        renderer.setDisplayMode(withSkin ? DisplayMode::Skin : DisplayMode::Balls);

        QOpenGLFramebufferObjectFormat fboFormat;
        fboFormat.setAttachment(QOpenGLFramebufferObject::Depth);
        fboFormat.setSamples(4);
        QOpenGLFramebufferObject fbo(*pixels, fboFormat);
        if (!fbo.isValid())
            return needsDisplay(QStringLiteral("no framebuffer of %1 could be made").arg(sizeText));
#ifdef NEREID_HAVE_SKIN
        SkinOptions skinOptions;
        skinOptions.preserveVolume = document.preserveVolume;
#endif
        for (std::size_t i = 0; i < frames.size(); ++i) {
            evaluatePoseInto(pose, graph, frames[i]);
#ifdef NEREID_HAVE_SKIN
            if (withSkin) {
                const SkinMesh skin = buildSkin(skinInputFromPose(graph, pose), skinOptions);
                skinOptions.alphaHint = skin.alpha; // the next frame's pose is close to this one
                renderer.setSkin(skinGeometry(skin.mesh));
            }
#endif
            fbo.bind();
            gl.context().functions()->glViewport(0, 0, pixels->width(), pixels->height());
            renderer.setBalls(graph, pose, {});
            renderer.render(camera);
            const QImage image = fbo.toImage();
            const QString path = framePath(output, int(std::lround(frames[i])));
            if (!image.save(path)) {
                renderer.release();
                return invalidFile(path, QStringLiteral("could not be written"));
            }
            result.out += path.toUtf8() + '\n';
        }
        renderer.release();
    }
    gl.doneCurrent();
    return result;
}

} // namespace nereid
